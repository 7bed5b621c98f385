#include "drivers/socketcan/can_master.hpp"

#include <stdexcept>

namespace stance::can {

CanMaster::CanMaster(CanBus& bus, const NetworkLayout& layout)
    : endpoint_(bus), layout_(layout), heartbeat_(layout.heartbeat_period) {
  if (std::string p = layout_problem(layout); !p.empty()) throw std::invalid_argument(p);
}

void CanMaster::service() {
  endpoint_.poll();
  const Nanos t = now();
  if (heartbeat_on_ && heartbeat_.due(t)) {
    endpoint_.send(canopen::encode_heartbeat(layout_.controller, canopen::NmtState::operational));
    heartbeat_.sent(t);
  }
}

IoStatus CanMaster::send_sync() {
  sync_counter_ = canopen::next_sync_counter(sync_counter_);
  IoStatus s = endpoint_.send(canopen::encode_sync(sync_counter_));
  if (s) ++syncs_;
  service();
  return s;
}

void CanMaster::publish_state(const ControllerState& s) {
  const Nanos t = now();
  if (last_state_ && *last_state_ == s && t - last_state_sent_ < layout_.controller_state_period) {
    return;
  }
  if (endpoint_.send(encode_controller_state(layout_, s))) {
    last_state_ = s;
    last_state_sent_ = t;
  }
}

IoStatus CanMaster::send_nmt(canopen::NmtCommand c, canopen::NodeId node) {
  return endpoint_.send(canopen::encode_nmt(c, node));
}

bool CanMaster::await(const std::function<bool()>& done, Nanos timeout) {
  const Nanos deadline = now() + timeout;
  while (true) {
    service();
    if (done()) return true;
    const Nanos left = deadline - now();
    if (left <= 0) return false;
    endpoint_.bus().wait_readable(std::min<Nanos>(left, from_ms(1)));
  }
}

std::string bus_state_problem(const CanMaster& m) {
  switch (m.bus_state()) {
    case BusState::ok: return {};
    case BusState::error_passive: return "CAN controller error-passive";
    case BusState::bus_off: return "CAN controller bus-off";
  }
  return {};
}

}  // namespace stance::can
