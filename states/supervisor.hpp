#pragma once
// The supervisor (design.md, "The supervisor"): one pure update per tick. Time, sensor
// summaries, the fault policy's demand and the operator's command come in as values; the
// next Decision and the events it caused come out. No clock, no I/O.
//
// Order inside one tick, highest precedence first (PX4 failsafe style):
//   1. a finished ramp becomes a hold            (info event)
//   2. estop                                      (fault, stim_off)
//   3. the fault demand: latch or raise a fault; a warn is only reported
//   4. events of the current state: disturbance, end, settle, recovery timeout
//   5. the operator's command, judged against the state after 1-4 (design.md's matrix)
// Every state change and every accepted command emits one event with a Reason; every
// refusal emits a `refused` event and leaves the Decision exactly as it would be without
// the command.
#include <optional>
#include <string>
#include <vector>

#include "control/setpoint.hpp"
#include "core/geometry.hpp"
#include "core/time.hpp"
#include "safety/fault_action.hpp"
#include "states/supervisor_config.hpp"
#include "states/types.hpp"

namespace stance::states {

struct SupervisorInputs {
  bool cop_valid = false;   // false: CoP detectors and settling ignore cop_mm / cop_speed
  Vec2 cop_mm{};            // whole-body CoP, design frame (seed 001 eq 2)
  double cop_speed_mm_s = 0.0;
  double walker_change_n = 0.0;  // |walker force - its quiet reference|, computed by the caller
  bool actuator_busy = false;    // the actuator announcing a pull
  bool stimulation_at_zero = false;  // every channel reports 0 as applied (needed by ack -> sit)
  std::optional<std::string> pre_stand_failure;  // name of the failing pre-stand check
  // Why the joint controller cannot run now (joint sensors absent, stale, not finite), or
  // empty: `controller joint` is refused while this is set.
  std::optional<std::string> joint_sensors_problem;
};

struct Update {
  Decision decision;
  std::vector<Event> events;
};

// Seated, every baseline 0, erect posture and target; feedback as the operator set it; the
// profile's controller ([control] mode).
Decision initial_decision(const SupervisorConfig& cfg, bool feedback_on);

Update update(Nanos now, const Decision& last, const SupervisorInputs& in,
              const safety::FaultDemand& faults, const std::optional<Command>& cmd,
              const SupervisorConfig& cfg);

// The same, in place: `d` goes from last tick's Decision to this tick's, and events are
// appended to `events`. Steady ticks allocate nothing (for the paced loop).
void update_in_place(Nanos now, Decision& d, const SupervisorInputs& in,
                     const safety::FaultDemand& faults, const std::optional<Command>& cmd,
                     const SupervisorConfig& cfg, std::vector<Event>& events);

// The closed-loop rule: feedback on, a closed-loop state (stand, lean-target, perturbed,
// recovery), not frozen by hold_baseline, and not in a sit-to-stand or stand-to-sit ramp.
// Posture-change ramps run closed loop: target and baseline ramp together.
bool closed_loop_rule(const Decision& d);

// What the controller needs this tick. Baseline and target are evaluated at `now` (so they
// ramp); closed_loop and reset_integrators are what update() decided for this tick.
control::Setpoint to_setpoint(const Decision& d, Nanos now);

}  // namespace stance::states
