#pragma once
// Seed 002 (002_3be28fffbd852206.txt) §IV.A's PD plus gravity compensation, in joint space on
// the active DOFs:
//   tau_d = KP (theta_ref - theta) - KD theta_dot + G(theta)
// with G the gravity moment of the current posture from control's own body model
// (control/body_model.hpp, gravity_moments_on: a passive hip's share moves to its active
// partner), and the desired moments turned into PWs by the per-tick inverse of
// control/muscle_allocation.hpp within each muscle's band [floor, p_max]. Seed 002 writes the
// gains as KP = 1000 I N m/rad and KD = 300 I N m s/rad (I the identity) and regulates Table 2's
// Case VI: rA_DP, lA_DP, rK_FE, lK_FE, lH_AA, rH_FE. Pure: no clock, no I/O; one call per tick.
#include <array>
#include <vector>

#include "config/profile.hpp"
#include "control/body_model.hpp"
#include "control/muscle_allocation.hpp"
#include "core/sensors.hpp"

namespace stance::control {

// Seed 002 Table 2, Case VI, as §IV.A's text reads it.
inline constexpr std::array<Joint, 6> kSeed002CaseVI{Joint::r_ankle_pf, Joint::l_ankle_pf,
                                                     Joint::r_knee_fe,  Joint::l_knee_fe,
                                                     Joint::l_hip_ab,   Joint::r_hip_fe};

struct PdGravitySettings {
  double kp_nm_per_rad = 1000.0;   // seed 002 §IV.A: 1000 I
  double kd_nm_s_per_rad = 300.0;  // 300 I
  JointMask active = case_vi();
  // Per muscle in profile order (the joint_min_us, not yet a profile key); empty =
  // each muscle's p_norm_us.
  std::vector<double> floor_us;

  static JointMask case_vi() {
    JointMask m{};
    for (const Joint j : kSeed002CaseVI) m[joint_index(j)] = true;
    return m;
  }
};

struct PdGravityOutput {
  JointVector pd_nm{};                     // KP e - KD theta_dot on active DOFs, 0 elsewhere
  JointVector gravity_nm{};                // G(theta) on active DOFs, 0 elsewhere
  JointVector desired_nm{};                // their sum
  const Allocation* allocation = nullptr;  // excitations, PWs (profile order), achieved moments
};

class PdGravity {
 public:
  // Throws std::invalid_argument naming the setting: gains not finite and >= 0, no active DOF,
  // and whatever BodyModel and MuscleAllocation refuse (subject mass/height, muscles, floors).
  PdGravity(const config::Profile& profile, const PdGravitySettings& settings);

  // One tick. `reference` and `measured.angle` in rad, `measured.velocity` in rad/s. A DOF
  // whose desired moment is not finite (a NaN angle, rate or reference, on it or on a joint its
  // gravity moment depends on) gets none: its muscles stay at their floor rather than follow a
  // NaN. Allocation-free.
  const PdGravityOutput& compute(const JointVector& reference, const JointSample& measured);

  const BodyModel& body() const { return body_; }
  const MuscleAllocation& allocation() const { return allocation_; }
  const PdGravitySettings& settings() const { return settings_; }

 private:
  PdGravitySettings settings_;
  BodyModel body_;
  MuscleAllocation allocation_;
  PdGravityOutput out_;
};

}  // namespace stance::control
