#pragma once
// Rung 2's muscle joint moments: rung 1's (sim/joint_moments.hpp add_muscle_moments: drive x
// table moment x share x moment-angle factor x moment-velocity factor) with each action scaled
// by its moment arm's ratio to the reference posture's, r(angle) / r(0) (moment_arms.hpp). The
// table's moments are the muscle force times the arm at the reference posture; away from it
// the same force acts on Delp's arm. At the reference posture the ratio is exactly 1, so rung 2
// makes rung 1's moments there.
//
// What the ratio changes, and what it does not double-count: the table's moment-angle factor
// (sim/muscle_table.cpp, linear fits shaped after joint-torque curves) is kept as the
// force-length part, as seed 000 §III.D reads the knee's ("vastii length-tension properties").
// The joint's angular velocity is turned into the muscle's by the same ratio (a shorter arm
// shortens the muscle more slowly for the same joint rate), so the moment-velocity factor sees
// fibre velocity as rung 1 does at the reference.
#include <array>
#include <vector>

#include "sim/joint_moments.hpp"
#include "sim/mujoco/moment_arms.hpp"
#include "sim/muscle.hpp"

namespace stance::sim::mujoco {

class ArmScaledMoments {
 public:
  // One ratio per action of each of the bank's muscles, looked up once.
  explicit ArmScaledMoments(const MuscleBank& muscles);

  // Adds every muscle's moment into `out` (each DOF's positive sense). `muscles` must be the
  // bank this was built for (the same units in the same order); throws std::logic_error if
  // its size differs.
  void add(const MuscleBank& muscles, const JointKinematics& k, JointMoments& out) const;

  // The ratio of muscle `unit`'s action `action` (MuscleGroup::actions order) at `angle_rad`.
  double ratio(std::size_t unit, std::size_t action, double angle_rad) const {
    return ratios_[unit][action].at(angle_rad);
  }

 private:
  std::vector<std::array<ArmRatio, 3>> ratios_;  // [unit][action]
};

}  // namespace stance::sim::mujoco
