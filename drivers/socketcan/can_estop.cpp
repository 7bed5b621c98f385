#include "drivers/socketcan/can_estop.hpp"

namespace stance::can {

namespace {
constexpr Nanos kAliveTimeout = from_seconds(1.0);
}  // namespace

CanEstopInput::CanEstopInput(CanMaster& master)
    : master_(master), link_(master, master.layout().estop, "e-stop button") {
  master_.endpoint().on(canopen::cob::tpdo1 + master.layout().estop, [this](const CanFrame& f) {
    const Decoded<estop::StateFrame> s = estop::decode_state(master_.layout(), f);
    if (!s) {
      master_.endpoint().reject(f, s.error);
      return;
    }
    seen_ = true;
    pressed_ = s->pressed;
    state_at_ = f.timestamp;
  });
}

drivers::IoResult CanEstopInput::on_configure() {
  std::string error;
  if (link_.await_alive(kAliveTimeout, error)) return drivers::IoResult::ok;
  set_error(error);
  return drivers::IoResult::error;
}

drivers::IoResult CanEstopInput::on_activate() {
  std::string error;
  if (!link_.start(kAliveTimeout, error)) {
    set_error(error);
    return drivers::IoResult::error;
  }
  active_since_ = master_.now();
  // The button box announces its state as soon as it is operational.
  if (!master_.await([this] { return seen_ && state_at_ >= active_since_; }, kAliveTimeout)) {
    set_error(link_.what() + ": no state PDO within 1 s of NMT start");
    return drivers::IoResult::error;
  }
  return drivers::IoResult::ok;
}

drivers::IoResult CanEstopInput::on_deactivate() {
  link_.stop();
  return drivers::IoResult::ok;
}

drivers::IoResult CanEstopInput::do_read(drivers::EstopState& state) {
  master_.service();
  const Nanos t = master_.now();
  state.pressed = pressed_;
  state.stamp = seen_ ? state_at_ : 0;
  state.link_lost = false;
  state.why.clear();
  std::string why = link_.problem();
  const Nanos last = seen_ ? state_at_ : active_since_;
  if (why.empty() && t - last > master_.layout().estop_timeout) {
    why = link_.what() + ": no valid state PDO for " + std::to_string((t - last) / 1'000'000) +
          " ms (timeout " + std::to_string(master_.layout().estop_timeout / 1'000'000) + " ms)";
  }
  if (!why.empty()) {
    state.link_lost = true;
    state.why = why;
    set_error(std::string(device_name()) + ": " + why);
    return drivers::IoResult::error;
  }
  if (pressed_) state.why = link_.what() + ": pressed";
  return drivers::IoResult::ok;
}

}  // namespace stance::can
