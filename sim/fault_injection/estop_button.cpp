#include "sim/fault_injection/estop_button.hpp"

namespace stance::sim::faults {

drivers::IoResult SimEstopButton::do_read(drivers::EstopState& state) {
  const Nanos now = world_.now();
  state.pressed = injector_.estop_pressed(now);
  state.link_lost = false;
  state.stamp = now;
  state.why = state.pressed ? "e-stop button pressed (scenario estop_input press)" : "";
  return drivers::IoResult::ok;
}

}  // namespace stance::sim::faults
