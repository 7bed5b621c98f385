#pragma once
// CANopen (CiA 301) network management as stance uses it: the predefined connection set of
// COB-IDs (function code << 7 | node id), NMT node control, heartbeat and SYNC. Encoders build
// frames; decoders reject anything CiA 301 does not allow, with the reason.
#include <cstdint>
#include <optional>
#include <string_view>

#include "drivers/socketcan/can_frame.hpp"
#include "drivers/socketcan/decode_result.hpp"

namespace stance::can::canopen {

using NodeId = std::uint8_t;  // 1..127
constexpr bool valid_node(unsigned n) { return n >= 1 && n <= 127; }

// CiA 301 §7.3.3, predefined connection set.
namespace cob {
constexpr std::uint32_t nmt = 0x000;
constexpr std::uint32_t sync = 0x080;
constexpr std::uint32_t emcy = 0x080;   // + node
constexpr std::uint32_t tpdo1 = 0x180;  // + node: device -> controller
constexpr std::uint32_t rpdo1 = 0x200;  // + node: controller -> device
constexpr std::uint32_t tpdo2 = 0x280;
constexpr std::uint32_t rpdo2 = 0x300;
constexpr std::uint32_t tpdo3 = 0x380;
constexpr std::uint32_t rpdo3 = 0x400;
constexpr std::uint32_t tpdo4 = 0x480;
constexpr std::uint32_t rpdo4 = 0x500;
constexpr std::uint32_t sdo_tx = 0x580;  // + node: server (device) -> client
constexpr std::uint32_t sdo_rx = 0x600;  // + node: client -> server (device)
constexpr std::uint32_t heartbeat = 0x700;
}  // namespace cob

// NMT node control (CiA 301 §7.2.8.3.1): 000#<cs><node>, node 0 = every node.
enum class NmtCommand : std::uint8_t {
  start = 0x01,
  stop = 0x02,
  enter_pre_operational = 0x80,
  reset_node = 0x81,
  reset_communication = 0x82,
};
std::string_view to_string(NmtCommand c);

struct NmtMessage {
  NmtCommand command = NmtCommand::start;
  NodeId node = 0;  // 0: all nodes
  bool addresses(NodeId n) const { return node == 0 || node == n; }
};
CanFrame encode_nmt(NmtCommand command, NodeId node);
Decoded<NmtMessage> decode_nmt(const CanFrame& f);

// NMT states as heartbeats carry them (CiA 301 §7.2.8.3.2.1).
enum class NmtState : std::uint8_t {
  boot_up = 0x00,
  stopped = 0x04,
  operational = 0x05,
  pre_operational = 0x7F,
};
std::string_view to_string(NmtState s);

struct Heartbeat {
  NodeId node = 0;
  NmtState state = NmtState::boot_up;
};
CanFrame encode_heartbeat(NodeId node, NmtState state);
Decoded<Heartbeat> decode_heartbeat(const CanFrame& f);

// SYNC (CiA 301 §7.2.5): no data, or a counter 1..240.
struct Sync {
  std::optional<std::uint8_t> counter;
};
CanFrame encode_sync(std::optional<std::uint8_t> counter);
Decoded<Sync> decode_sync(const CanFrame& f);
// The counter after `c`: 1..240, wrapping to 1.
constexpr std::uint8_t next_sync_counter(std::uint8_t c) {
  return static_cast<std::uint8_t>(c >= 240 ? 1 : c + 1);
}

// Node id of a frame in a function-code range (e.g. cob::heartbeat), or nothing.
std::optional<NodeId> node_of(const CanFrame& f, std::uint32_t function_base);

// Checks shared by every decoder: a classic data frame with a standard id, `len` bytes.
// Empty when fine, else the reason.
std::string classic_shape_problem(const CanFrame& f, std::size_t len, std::string_view what);

}  // namespace stance::can::canopen
