#pragma once
// The subject_engine fault (issue 13 "Bad input"): the 3-D subject's physics engine state is
// corrupted at a time, so that what a real engine failure does to a run can be shown end to
// end: the subject reports an engine fault ("MuJoCo: ..."), is held by the harness, and its
// simulated sensors fail with that message (sim/sim_drivers.cpp), which the control loop's
// fault policy then handles as lost sensors. Only rung 2 has an engine state to corrupt; rung
// 1 (the two-plane model) is plain C++ arithmetic with no engine.
#include <string>

#include "sim/fault_injection/fault_spec.hpp"
#include "sim/subject.hpp"

namespace stance::sim::faults {

// Empty when `subject` can take `spec` (a subject_engine fault needs the 3-D subject), else
// the rule broken, naming the subject that runs.
std::string check_engine_target(const FaultSpec& spec, const Subject& subject);

// Whether the subject's engine integrates its state now. Rung 2 is kinematic while seated and
// in the transfers (sim/mujoco/mujoco_subject.hpp): its dynamics run only while standing, and a
// rise's release replaces the engine's state, so a state corrupted before then would never be
// integrated. The injector therefore writes a subject_engine fault at the first instant at or
// after its onset when this is true.
bool engine_integrating(const Subject& subject);

// Writes the fault into the subject's engine state now: for `nan`, NaN into every generalized
// velocity (mjData::qvel), the state MuJoCo integrates next. Throws std::invalid_argument when
// check_engine_target() refuses.
void corrupt_engine_state(const FaultSpec& spec, Subject& subject);

}  // namespace stance::sim::faults
