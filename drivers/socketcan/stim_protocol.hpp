#pragma once
// stance's CANopen-style stimulator profile (docs/can_protocol.md, "Stimulator"). Three
// channels per 8-byte frame, the data bytes read as one little-endian 64-bit word:
//
// Command (RPDO1, 0x200 + node) and keep-alive baseline (RPDO2, 0x300 + node):
//   bits 0-3 group g (channels 3g+1 .. 3g+3), bits 4-7 sequence (mod 16, one per write)
//   per channel k = 0..2 at bit 8 + 18k: PW (8 bits, us), amplitude (10 bits, 0.1 mA)
//   bits 62-63 reserved, 0
// Status (TPDO1, 0x180 + node), every SYNC, one frame per group:
//   bits 0-3 group; per channel k at bit 4 + 20k: applied PW (8), applied amplitude (10),
//   channel state (2: 0 ok, 1 electrode error, 2 output error, 3 off)
// Stimulator state (TPDO2, 0x280 + node), every SYNC, 3 bytes:
//   byte 0 mode (StimMode), byte 1 bits 0-3 last accepted command sequence, bit 4 a keep-alive
//   baseline has been received, bits 5-7 reserved 0; byte 2 rejected frames (mod 256)
// EMCY 0x080 + node: 0xFF10 electrode error, 0xFF20 output error, 0x0000 reset; manufacturer
//   byte 0 = channel.
// Decoders reject: wrong COB-ID or length, reserved bits set, a group beyond the stimulator's
// channels, PW over the hardware maximum, amplitude over the maximum, a nonzero setting for a
// channel number the stimulator does not have.
#include <array>
#include <cstdint>
#include <string_view>
#include <vector>

#include "core/stimulation.hpp"
#include "drivers/socketcan/canopen.hpp"
#include "drivers/socketcan/network_layout.hpp"

namespace stance::can::stim {

constexpr int kChannelsPerFrame = 3;
constexpr int groups_for(int channels) { return (channels + kChannelsPerFrame - 1) / kChannelsPerFrame; }

constexpr std::uint16_t kEmcyElectrode = 0xFF10;
constexpr std::uint16_t kEmcyOutput = 0xFF20;

// Manufacturer-specific objects of the stimulator (SDO).
namespace obj {
constexpr std::uint16_t channel_count = 0x2000;   // u8, read only
constexpr std::uint16_t pw_max = 0x2001;          // u8 us, read only
constexpr std::uint16_t keepalive = 0x2100;       // sub 1 hold ms, 2 ramp ms, 3 command timeout ms (u16)
constexpr std::uint16_t consumer_heartbeat = 0x1016;  // sub 1: (node << 16) | ms (CiA 301)
}  // namespace obj

enum class StimMode : std::uint8_t {
  idle = 0,            // NMT not operational: every output 0
  normal = 1,          // applying commands
  keepalive_hold = 2,  // controller silent: holding the keep-alive baseline
  keepalive_ramp = 3,  // ramping the baseline down to 0
  keepalive_off = 4,   // ramp finished: outputs 0 until NMT start again
};
std::string_view to_string(StimMode m);

struct ChannelSetting {
  int pw_us = 0;
  int amplitude_da = 0;  // 0.1 mA units (deci-milliampere)
};
struct ChannelReadback {
  int pw_us = 0;
  int amplitude_da = 0;
  ChannelState state = ChannelState::ok;
};

struct CommandFrame {
  int group = 0;
  int sequence = 0;  // 0..15
  std::array<ChannelSetting, kChannelsPerFrame> channel{};
  int first_channel() const { return group * kChannelsPerFrame + 1; }
};
struct StatusFrame {
  int group = 0;
  std::array<ChannelReadback, kChannelsPerFrame> channel{};
  int first_channel() const { return group * kChannelsPerFrame + 1; }
};
struct StateFrame {
  StimMode mode = StimMode::idle;
  int last_sequence = 0;
  bool baseline_received = false;
  int rejected = 0;  // mod 256
};

// Amplitude mA -> 0.1 mA units, rounded down: the stimulator never delivers more charge than
// the interlock allowed.
int amplitude_to_da(double amplitude_ma);
constexpr double da_to_ma(int da) { return da * 0.1; }

// `baseline` selects RPDO2 (keep-alive baseline) instead of RPDO1 (command).
CanFrame encode_command(const NetworkLayout& l, const CommandFrame& c, bool baseline);
Decoded<CommandFrame> decode_command(const NetworkLayout& l, const CanFrame& f, bool baseline);
CanFrame encode_status(const NetworkLayout& l, const StatusFrame& s);
Decoded<StatusFrame> decode_status(const NetworkLayout& l, const CanFrame& f);
CanFrame encode_state(const NetworkLayout& l, const StateFrame& s);
Decoded<StateFrame> decode_state(const NetworkLayout& l, const CanFrame& f);

// One write: per-channel settings indexed by channel number - 1 (size = l.stim_channels),
// split into every group's frame, all with `sequence`.
std::vector<CanFrame> encode_all_groups(const NetworkLayout& l,
                                        const std::vector<ChannelSetting>& by_channel,
                                        int sequence, bool baseline);

}  // namespace stance::can::stim
