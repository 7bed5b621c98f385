#include "drivers/socketcan/stim_protocol.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "drivers/socketcan/bit_field.hpp"

namespace stance::can::stim {

namespace {

constexpr unsigned kCmdChannelLsb = 8;
constexpr unsigned kCmdChannelBits = 18;
constexpr unsigned kStatusChannelLsb = 4;
constexpr unsigned kStatusChannelBits = 20;

std::uint32_t command_cob(const NetworkLayout& l, bool baseline) {
  return (baseline ? canopen::cob::rpdo2 : canopen::cob::rpdo1) + l.stimulator;
}

int max_amplitude_da(const NetworkLayout& l) {
  return static_cast<int>(std::floor(l.stim_amplitude_max_ma * 10.0 + 1e-9));
}

// Range checks shared by command and status: empty when the channel's values are allowed.
std::string setting_problem(const NetworkLayout& l, int channel, int pw, int amplitude_da,
                            std::string_view what) {
  const bool absent_but_set = channel > l.stim_channels && (pw != 0 || amplitude_da != 0);
  if (!absent_but_set && pw <= l.stim_pw_max_us && amplitude_da <= max_amplitude_da(l)) return {};
  const std::string where = std::string(what) + ": channel " + std::to_string(channel);
  if (channel > l.stim_channels && (pw != 0 || amplitude_da != 0)) {
    return where + " does not exist (the stimulator has " + std::to_string(l.stim_channels) +
           ") but is set to " + std::to_string(pw) + " us / " + std::to_string(amplitude_da) +
           " x 0.1 mA";
  }
  if (pw > l.stim_pw_max_us) {
    return where + ": PW " + std::to_string(pw) + " us over the hardware maximum " +
           std::to_string(l.stim_pw_max_us) + " us";
  }
  if (amplitude_da > max_amplitude_da(l)) {
    return where + ": amplitude " + std::to_string(amplitude_da / 10.0) + " mA over the maximum " +
           std::to_string(l.stim_amplitude_max_ma) + " mA";
  }
  return {};
}

std::string group_problem(const NetworkLayout& l, int group, std::string_view what) {
  if (group >= groups_for(l.stim_channels)) {
    return std::string(what) + ": group " + std::to_string(group) + " (channels " +
           std::to_string(group * 3 + 1) + "-" + std::to_string(group * 3 + 3) +
           ") beyond the stimulator's " + std::to_string(l.stim_channels) + " channels";
  }
  return {};
}

}  // namespace

std::string_view to_string(StimMode m) {
  switch (m) {
    case StimMode::idle: return "idle";
    case StimMode::normal: return "normal";
    case StimMode::keepalive_hold: return "keep-alive hold";
    case StimMode::keepalive_ramp: return "keep-alive ramp-down";
    case StimMode::keepalive_off: return "keep-alive off";
  }
  return "?";
}

int amplitude_to_da(double amplitude_ma) {
  if (!std::isfinite(amplitude_ma) || amplitude_ma <= 0.0) return 0;
  // 1e-9 absorbs binary representation error (20.0 * 10 must stay 200, not 199).
  return static_cast<int>(std::floor(amplitude_ma * 10.0 + 1e-9));
}

CanFrame encode_command(const NetworkLayout& l, const CommandFrame& c, bool baseline) {
  if (c.group < 0 || c.group > 15 || c.sequence < 0 || c.sequence > 15) {
    throw std::invalid_argument("stimulator command: group and sequence must be 0-15");
  }
  std::uint64_t w = 0;
  put_bits(w, 0, 4, static_cast<std::uint32_t>(c.group));
  put_bits(w, 4, 4, static_cast<std::uint32_t>(c.sequence));
  for (int k = 0; k < kChannelsPerFrame; ++k) {
    const ChannelSetting& s = c.channel[static_cast<std::size_t>(k)];
    if (s.pw_us < 0 || s.pw_us > 255 || s.amplitude_da < 0 || s.amplitude_da > 1023) {
      throw std::invalid_argument("stimulator command: PW or amplitude does not fit its field");
    }
    const unsigned lsb = kCmdChannelLsb + kCmdChannelBits * static_cast<unsigned>(k);
    put_bits(w, lsb, 8, static_cast<std::uint32_t>(s.pw_us));
    put_bits(w, lsb + 8, 10, static_cast<std::uint32_t>(s.amplitude_da));
  }
  CanFrame f = classic_frame(command_cob(l, baseline), {0, 0, 0, 0, 0, 0, 0, 0});
  set_frame_word(f, w);
  return f;
}

Decoded<CommandFrame> decode_command(const NetworkLayout& l, const CanFrame& f, bool baseline) {
  using R = Decoded<CommandFrame>;
  const char* what = baseline ? "stimulator baseline RPDO2" : "stimulator command RPDO1";
  if (f.id != command_cob(l, baseline) || f.extended) return R::reject(std::string(what) + ": wrong COB-ID");
  if (std::string p = canopen::classic_shape_problem(f, 8, what); !p.empty()) return R::reject(p);
  const std::uint64_t w = frame_word(f);
  if (bits(w, 62, 2) != 0) return R::reject(std::string(what) + ": reserved bits 62-63 set");
  CommandFrame c;
  c.group = static_cast<int>(bits(w, 0, 4));
  c.sequence = static_cast<int>(bits(w, 4, 4));
  if (std::string p = group_problem(l, c.group, what); !p.empty()) return R::reject(p);
  for (int k = 0; k < kChannelsPerFrame; ++k) {
    const unsigned lsb = kCmdChannelLsb + kCmdChannelBits * static_cast<unsigned>(k);
    ChannelSetting& s = c.channel[static_cast<std::size_t>(k)];
    s.pw_us = static_cast<int>(bits(w, lsb, 8));
    s.amplitude_da = static_cast<int>(bits(w, lsb + 8, 10));
    if (std::string p = setting_problem(l, c.first_channel() + k, s.pw_us, s.amplitude_da, what);
        !p.empty()) {
      return R::reject(p);
    }
  }
  return R::ok(c);
}

CanFrame encode_status(const NetworkLayout& l, const StatusFrame& s) {
  std::uint64_t w = 0;
  put_bits(w, 0, 4, static_cast<std::uint32_t>(s.group));
  for (int k = 0; k < kChannelsPerFrame; ++k) {
    const ChannelReadback& c = s.channel[static_cast<std::size_t>(k)];
    const unsigned lsb = kStatusChannelLsb + kStatusChannelBits * static_cast<unsigned>(k);
    put_bits(w, lsb, 8, static_cast<std::uint32_t>(c.pw_us));
    put_bits(w, lsb + 8, 10, static_cast<std::uint32_t>(c.amplitude_da));
    put_bits(w, lsb + 18, 2, static_cast<std::uint32_t>(c.state));
  }
  CanFrame f = classic_frame(canopen::cob::tpdo1 + l.stimulator, {0, 0, 0, 0, 0, 0, 0, 0});
  set_frame_word(f, w);
  return f;
}

Decoded<StatusFrame> decode_status(const NetworkLayout& l, const CanFrame& f) {
  using R = Decoded<StatusFrame>;
  const char* what = "stimulator status TPDO1";
  if (f.id != canopen::cob::tpdo1 + l.stimulator || f.extended) {
    return R::reject(std::string(what) + ": wrong COB-ID");
  }
  if (std::string p = canopen::classic_shape_problem(f, 8, what); !p.empty()) return R::reject(p);
  const std::uint64_t w = frame_word(f);
  StatusFrame s;
  s.group = static_cast<int>(bits(w, 0, 4));
  if (std::string p = group_problem(l, s.group, what); !p.empty()) return R::reject(p);
  for (int k = 0; k < kChannelsPerFrame; ++k) {
    const unsigned lsb = kStatusChannelLsb + kStatusChannelBits * static_cast<unsigned>(k);
    ChannelReadback& c = s.channel[static_cast<std::size_t>(k)];
    c.pw_us = static_cast<int>(bits(w, lsb, 8));
    c.amplitude_da = static_cast<int>(bits(w, lsb + 8, 10));
    c.state = static_cast<ChannelState>(bits(w, lsb + 18, 2));
    if (std::string p = setting_problem(l, s.first_channel() + k, c.pw_us, c.amplitude_da, what);
        !p.empty()) {
      return R::reject(p);
    }
  }
  return R::ok(s);
}

CanFrame encode_state(const NetworkLayout& l, const StateFrame& s) {
  CanFrame f = classic_frame(canopen::cob::tpdo2 + l.stimulator, {0, 0, 0});
  f.data[0] = static_cast<std::uint8_t>(s.mode);
  f.data[1] = static_cast<std::uint8_t>((s.last_sequence & 0x0F) | (s.baseline_received ? 0x10 : 0));
  f.data[2] = static_cast<std::uint8_t>(s.rejected & 0xFF);
  return f;
}

Decoded<StateFrame> decode_state(const NetworkLayout& l, const CanFrame& f) {
  using R = Decoded<StateFrame>;
  const char* what = "stimulator state TPDO2";
  if (f.id != canopen::cob::tpdo2 + l.stimulator || f.extended) {
    return R::reject(std::string(what) + ": wrong COB-ID");
  }
  if (std::string p = canopen::classic_shape_problem(f, 3, what); !p.empty()) return R::reject(p);
  if (f.data[0] > static_cast<std::uint8_t>(StimMode::keepalive_off)) {
    return R::reject(std::string(what) + ": unknown mode " + std::to_string(f.data[0]));
  }
  if ((f.data[1] & 0xE0) != 0) return R::reject(std::string(what) + ": reserved bits 5-7 set");
  StateFrame s;
  s.mode = static_cast<StimMode>(f.data[0]);
  s.last_sequence = f.data[1] & 0x0F;
  s.baseline_received = (f.data[1] & 0x10) != 0;
  s.rejected = f.data[2];
  return R::ok(s);
}

std::vector<CanFrame> encode_all_groups(const NetworkLayout& l,
                                        const std::vector<ChannelSetting>& by_channel,
                                        int sequence, bool baseline) {
  if (by_channel.size() != static_cast<std::size_t>(l.stim_channels)) {
    throw std::invalid_argument("stimulator command: " + std::to_string(by_channel.size()) +
                                " settings for " + std::to_string(l.stim_channels) + " channels");
  }
  std::vector<CanFrame> frames;
  const int groups = groups_for(l.stim_channels);
  frames.reserve(static_cast<std::size_t>(groups));
  for (int g = 0; g < groups; ++g) {
    CommandFrame c;
    c.group = g;
    c.sequence = sequence & 0x0F;
    for (int k = 0; k < kChannelsPerFrame; ++k) {
      const int index = g * kChannelsPerFrame + k;  // channel number - 1
      if (index < l.stim_channels) c.channel[static_cast<std::size_t>(k)] = by_channel[static_cast<std::size_t>(index)];
    }
    frames.push_back(encode_command(l, c, baseline));
  }
  return frames;
}

}  // namespace stance::can::stim
