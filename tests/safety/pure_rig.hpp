#pragma once
// One control tick wired as app/control_loop.cpp wires it (checks -> policy -> supervisor ->
// controller -> interlock -> re-check -> write), from the pure parts only, with inputs drawn
// by RandomInputs. Faster than the loop rig, and independent of app/.
#include "control/cop_controller.hpp"
#include "random_inputs.hpp"
#include "safety/monitor.hpp"
#include "states/supervisor.hpp"
#include "tick_assertions.hpp"

namespace stance::safety::testing {

class PureRig {
 public:
  PureRig(std::uint64_t seed, const config::Profile& profile);
  const TickObservation& tick();
  RandomInputs& inputs() { return inputs_; }
  const Sensors& sensors() const { return s_; }

 private:
  CheckContext context() const;

  const config::Profile& profile_;
  RandomInputs inputs_;
  states::SupervisorConfig cfg_;
  states::Decision d_;
  control::CopController controller_;
  Interlock interlock_;
  SafetyMonitor monitor_;
  InvariantChecker oracle_;
  Sensors s_;
  // The closed-loop floor of every tick of this sequence (interlock.hpp): seeds cycle through
  // cop, joint and blend, so the property tests cover every controller's band.
  FloorMode floor_mode_;
  Nanos now_ = 0;
  Nanos pull_until_ = -1;  // the actuator plays a pull until then
  TickObservation r_;
};

}  // namespace stance::safety::testing
