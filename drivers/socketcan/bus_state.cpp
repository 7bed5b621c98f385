#include "drivers/socketcan/bus_state.hpp"

#include <linux/can/error.h>

namespace stance::can {

std::string_view to_string(BusState s) {
  switch (s) {
    case BusState::ok: return "ok";
    case BusState::error_passive: return "error-passive";
    case BusState::bus_off: return "bus-off";
  }
  return "?";
}

std::string describe_error_frame(const CanFrame& f) {
  if (!f.error) return "not an error frame";
  std::string s;
  const auto add = [&s](std::string_view part) {
    if (!s.empty()) s += ", ";
    s += part;
  };
  if (f.id & CAN_ERR_TX_TIMEOUT) add("tx timeout");
  if (f.id & CAN_ERR_LOSTARB) add("lost arbitration");
  if (f.id & CAN_ERR_CRTL) {
    const std::uint8_t c = f.data[1];
    std::string what = "controller";
    if (c & CAN_ERR_CRTL_RX_OVERFLOW) what += " rx-overflow";
    if (c & CAN_ERR_CRTL_TX_OVERFLOW) what += " tx-overflow";
    if (c & CAN_ERR_CRTL_RX_WARNING) what += " rx-warning";
    if (c & CAN_ERR_CRTL_TX_WARNING) what += " tx-warning";
    if (c & CAN_ERR_CRTL_RX_PASSIVE) what += " rx-passive";
    if (c & CAN_ERR_CRTL_TX_PASSIVE) what += " tx-passive";
    if (c & CAN_ERR_CRTL_ACTIVE) what += " back-to-error-active";
    add(what);
  }
  if (f.id & CAN_ERR_PROT) add("protocol violation");
  if (f.id & CAN_ERR_TRX) add("transceiver");
  if (f.id & CAN_ERR_ACK) add("no ack");
  if (f.id & CAN_ERR_BUSOFF) add("bus-off");
  if (f.id & CAN_ERR_BUSERROR) add("bus error");
  if (f.id & CAN_ERR_RESTARTED) add("controller restarted");
#ifdef CAN_ERR_CNT
  if (f.id & CAN_ERR_CNT) {
    add("tec " + std::to_string(f.data[6]) + " rec " + std::to_string(f.data[7]));
  }
#endif
  if (s.empty()) s = "no error class bits";
  return s;
}

bool BusStateTracker::on_error_frame(const CanFrame& f) {
  if (!f.error) return false;
  ++error_frames_;
  const BusState before = state_;
  const std::uint8_t crtl = (f.id & CAN_ERR_CRTL) ? f.data[1] : 0;
  if (crtl & (CAN_ERR_CRTL_RX_OVERFLOW | CAN_ERR_CRTL_TX_OVERFLOW)) ++overflows_;
  if (crtl & (CAN_ERR_CRTL_RX_WARNING | CAN_ERR_CRTL_TX_WARNING)) ++warnings_;
  std::string cause;
  if (f.id & CAN_ERR_BUSOFF) {
    state_ = BusState::bus_off;
    cause = "CAN_ERR_BUSOFF";
    if (before != BusState::bus_off) ++bus_off_events_;
  } else if (f.id & CAN_ERR_RESTARTED) {
    state_ = BusState::ok;
    cause = "CAN_ERR_RESTARTED";
  } else if (crtl & CAN_ERR_CRTL_ACTIVE) {
    state_ = BusState::ok;
    cause = "CAN_ERR_CRTL_ACTIVE";
  } else if (crtl & (CAN_ERR_CRTL_RX_PASSIVE | CAN_ERR_CRTL_TX_PASSIVE)) {
    // Error passive is below bus-off: only a restart leaves bus-off.
    if (state_ != BusState::bus_off) state_ = BusState::error_passive;
    cause = "CAN_ERR_CRTL passive";
  }
  if (state_ == before) return false;
  last_change_ = std::string(to_string(before)) + " -> " + std::string(to_string(state_)) +
                 " (" + cause + ")";
  return true;
}

}  // namespace stance::can
