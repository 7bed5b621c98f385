#pragma once
// Coronal (frontal-plane) model: the two legs and the pelvis form a four-bar linkage over the
// feet (a trapezoid when the feet are wider apart than the hip joints), with the HAT rigid on
// the pelvis. One degree of freedom: sideways sway of the pelvis, which loads one foot and
// unloads the other — Winter's hip load/unload mechanism of mediolateral balance (Winter
// 1995, Gait Posture 3:193). Hip ab/adductors act between each leg and the pelvis; the ankles'
// inversion/eversion is passive. Coordinates: h = y (left) in the design frame, v = z.
#include "sim/anthropometry.hpp"
#include "sim/muscle_table.hpp"
#include "sim/plane.hpp"

namespace stance::sim {

struct CoronalState {
  double sway = 0.0;  // left leg's tilt from its upright tilt, top toward +y (left) positive
  double sway_rate = 0.0;
};

struct CoronalPose {
  PlaneVec hip_l, hip_r, leg_com_l, leg_com_r, hat_com, shoulder, waist;
  double tilt_l = 0.0, tilt_r = 0.0;  // each leg's tilt from vertical, top toward +y
  double pelvis = 0.0;                // pelvis roll, left side up positive (about +x)
};

struct CoronalLoads {
  double hip_abd_l = 0.0;  // abduction moments (muscle + passive), N*m
  double hip_abd_r = 0.0;
  PlaneVec shoulder_force{};  // external forces on the HAT
  PlaneVec waist_force{};
};

struct CoronalResult {
  double sway_accel = 0.0;
  PlaneVec momentum_rate{};          // sum of m a over legs + HAT
  double angular_momentum_rate = 0.0;  // about the floor origin, +x component
  double gravity_moment = 0.0;         // of legs + HAT about the floor origin, +x component
  double external_moment = 0.0;        // of the shoulder and waist forces about the origin
  double ankle_moment_l = 0.0;         // on each leg from its foot, about +x
  double ankle_moment_r = 0.0;
};

struct HipAbduction {
  double left = 0.0, right = 0.0;            // rad, from upright
  double left_rate = 0.0, right_rate = 0.0;  // rad/s
};

class CoronalModel {
 public:
  // Throws std::invalid_argument when the feet and hips cannot form the linkage.
  CoronalModel(const Anthropometry& a, double y_left_ankle, double y_right_ankle,
               double waist_above_hip);

  CoronalPose pose(double sway) const;
  CoronalResult evaluate(const CoronalState& s, const CoronalLoads& loads) const;
  HipAbduction hip_abduction(const CoronalState& s) const;
  // Centre of mass of legs + HAT, and its velocity.
  PlaneVec moving_com(const CoronalState& s) const;
  PlaneVec moving_com_velocity(const CoronalState& s) const;
  // d(point)/d(sway) of the shoulders, for the walker's reference.
  PlaneVec shoulder_jacobian(double sway) const;
  PlaneVec com_jacobian(double sway) const;

  double y_left_ankle() const { return y_l_; }
  double y_right_ankle() const { return y_r_; }
  double moving_mass() const { return 2.0 * leg_mass_ + hat_mass_; }

 private:
  struct Derivs {
    CoronalPose p, d1, d2;  // pose and its first and second derivatives in sway
  };
  // The linkage at `sway` and its central differences, memoised (see linkage_cache_).
  const Derivs& derivatives(double sway) const;
  CoronalPose solve_pose(double sway) const;  // the closed-form linkage, uncached

  double ankle_z_, y_l_, y_r_, leg_length_, hip_separation_;
  double leg_mass_, leg_com_, leg_inertia_, hat_mass_, hat_com_, hat_inertia_;
  double shoulder_, waist_;
  double tilt_l0_ = 0.0, tilt_r0_ = 0.0, pelvis0_ = 0.0;
  CoronalPose upright_{};  // solve_pose(0.0): the reference of whole_body_com and the shoulders

  // Speed only, never the result: a physics step asks for the linkage at the same sway about
  // twenty times (dynamics, hip angles, walker errors, truth, fall checks), and the next step
  // starts from the sway this one ended on. solve_pose is a pure function of sway, so handing
  // back the last solve for the same bit pattern gives bit-identical results (sim/README.md
  // "Speed"). Not safe for concurrent calls on one model: each World owns its model and steps
  // it from one thread.
  struct LinkageCache {
    bool valid = false;
    double sway = 0.0;
    Derivs d{};
  };
  mutable LinkageCache linkage_cache_;
};

}  // namespace stance::sim
