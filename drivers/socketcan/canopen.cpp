#include "drivers/socketcan/canopen.hpp"

#include <string>

namespace stance::can::canopen {

std::string_view to_string(NmtCommand c) {
  switch (c) {
    case NmtCommand::start: return "start";
    case NmtCommand::stop: return "stop";
    case NmtCommand::enter_pre_operational: return "enter pre-operational";
    case NmtCommand::reset_node: return "reset node";
    case NmtCommand::reset_communication: return "reset communication";
  }
  return "?";
}

std::string_view to_string(NmtState s) {
  switch (s) {
    case NmtState::boot_up: return "boot-up";
    case NmtState::stopped: return "stopped";
    case NmtState::operational: return "operational";
    case NmtState::pre_operational: return "pre-operational";
  }
  return "?";
}

std::string classic_shape_problem(const CanFrame& f, std::size_t len, std::string_view what) {
  // Called for every frame decoded: build text only for a frame that is wrong.
  if (!f.error && !f.extended && !f.fd && !f.remote && f.len == len) return {};
  const std::string w(what);
  if (f.error) return w + ": is an error frame";
  if (f.extended) return w + ": extended identifier (CANopen uses 11-bit ids)";
  if (f.fd) return w + ": CAN FD frame where a classic frame is required";
  if (f.remote) return w + ": remote frame (RTR is not used)";
  return w + ": length " + std::to_string(f.len) + ", expected " + std::to_string(len);
}

std::optional<NodeId> node_of(const CanFrame& f, std::uint32_t function_base) {
  if (f.extended || f.error || f.id <= function_base || f.id > function_base + 127) {
    return std::nullopt;
  }
  return static_cast<NodeId>(f.id - function_base);
}

CanFrame encode_nmt(NmtCommand command, NodeId node) {
  return classic_frame(cob::nmt, {static_cast<std::uint8_t>(command), node});
}

Decoded<NmtMessage> decode_nmt(const CanFrame& f) {
  using R = Decoded<NmtMessage>;
  if (f.id != cob::nmt) return R::reject("NMT: COB-ID is not 0x000");
  if (std::string p = classic_shape_problem(f, 2, "NMT"); !p.empty()) return R::reject(p);
  const std::uint8_t cs = f.data[0];
  const std::uint8_t node = f.data[1];
  switch (cs) {
    case 0x01: case 0x02: case 0x80: case 0x81: case 0x82: break;
    default: return R::reject("NMT: unknown command specifier " + hex(cs));
  }
  if (node > 127) return R::reject("NMT: node id " + std::to_string(node) + " over 127");
  return R::ok({static_cast<NmtCommand>(cs), node});
}

CanFrame encode_heartbeat(NodeId node, NmtState state) {
  return classic_frame(cob::heartbeat + node, {static_cast<std::uint8_t>(state)});
}

Decoded<Heartbeat> decode_heartbeat(const CanFrame& f) {
  using R = Decoded<Heartbeat>;
  const std::optional<NodeId> node = node_of(f, cob::heartbeat);
  if (!node) return R::reject("heartbeat: COB-ID outside 0x701-0x77F");
  if (std::string p = classic_shape_problem(f, 1, "heartbeat"); !p.empty()) return R::reject(p);
  const std::uint8_t s = f.data[0];
  if (s & 0x80) {
    return R::reject("heartbeat: toggle bit set (a node-guarding reply; stance uses heartbeats)");
  }
  switch (s) {
    case 0x00: case 0x04: case 0x05: case 0x7F: break;
    default: return R::reject("heartbeat: unknown NMT state " + hex(s));
  }
  return R::ok({*node, static_cast<NmtState>(s)});
}

CanFrame encode_sync(std::optional<std::uint8_t> counter) {
  if (counter) return classic_frame(cob::sync, {*counter});
  return classic_frame(cob::sync, {});
}

Decoded<Sync> decode_sync(const CanFrame& f) {
  using R = Decoded<Sync>;
  if (f.id != cob::sync || f.extended) return R::reject("SYNC: COB-ID is not 0x080");
  if (f.len == 0) {
    if (std::string p = classic_shape_problem(f, 0, "SYNC"); !p.empty()) return R::reject(p);
    return R::ok({});
  }
  if (std::string p = classic_shape_problem(f, 1, "SYNC"); !p.empty()) return R::reject(p);
  if (f.data[0] < 1 || f.data[0] > 240) {
    return R::reject("SYNC: counter " + std::to_string(f.data[0]) + " outside 1-240");
  }
  return R::ok({f.data[0]});
}

}  // namespace stance::can::canopen
