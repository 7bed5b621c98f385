#pragma once
// The MJCF (MuJoCo's XML) of the 3-D simulated subject, generated from the profile's mass,
// height and plate placement: the model of seed 000 (000_cc065218b069bf0a.txt) §II.A, nine
// segments, 15 anatomical DOF plus a 3-DOF lumbosacral joint, the pelvis free in space and
// each foot welded to its plate (the closed chain of double support). The text is kept with a
// run's provenance (MujocoSubject::mjcf()), so a run can be rebuilt from what it recorded.
//
// Frames: design.md's (x anterior, y left, z up, origin midway between the ankles at floor
// level). Every body frame is parallel to the world's in the reference posture (qpos0): feet
// flat on their plates, legs straight from each hip joint centre to its ankle, pelvis level,
// trunk upright. Each hinge's axis is chosen so that positive is the sense its name says
// (kJoints below); the muscle and sensor code relies on that, and tests/sim_mujoco checks it
// against the engine (a known torque gives a known acceleration).
#include <array>
#include <cstddef>
#include <string>
#include <string_view>

#include "config/profile.hpp"
#include "sim/mujoco/segment_parameters.hpp"

namespace stance::sim::mujoco {

// The 18 hinges in the model's order (after the pelvis' free joint).
enum class Hinge : std::uint8_t {
  lumbar_flexion,
  lumbar_bend_left,
  lumbar_rotation_left,
  r_hip_flexion,
  r_hip_abduction,
  r_hip_internal_rotation,
  r_knee_flexion,
  r_ankle_plantarflexion,
  r_ankle_inversion,
  l_hip_flexion,
  l_hip_abduction,
  l_hip_internal_rotation,
  l_knee_flexion,
  l_ankle_plantarflexion,
  l_ankle_inversion,
  count
};
constexpr std::size_t kHingeCount = static_cast<std::size_t>(Hinge::count);

struct HingeInfo {
  std::string_view name;
  // Axis in the parent-aligned frame, chosen so that positive = the name's sense.
  std::array<int, 3> axis;
};
const HingeInfo& hinge_info(Hinge h);

// Passive properties the MJCF gives directly (linear, about the reference posture); the
// nonlinear passive moments of rung 1 (sim/joint_moments.hpp) are added by MujocoSubject.
struct HingeLimits {
  double lower_rad, upper_rad;  // anatomical range (the engine's joint limit)
};
HingeLimits hinge_limits(Hinge h);

// The model for this subject. `physics_step_s` becomes the MJCF timestep.
std::string mjcf_for(const config::Profile& profile, const SegmentParameters& segments,
                     double physics_step_s);

}  // namespace stance::sim::mujoco
