#pragma once
// Each muscle group's moment arm on each DOF it crosses as a function of that DOF's angle, for
// rung 2 (issue 13: "moment arms per DOF from a cited source"). Lower limb: the geometry of
// Delp et al. 1990 (IEEE TBME 37:757) as distributed in OpenSim's gait2392; trunk: the erector
// spinae of Anderson & Pandy 1999 in the same model (see moment_arms.cpp for every row).
//
// Angles are in the DOF's positive sense of sim/muscle_table.hpp (ankle plantarflexion, knee
// extension, hip extension, hip abduction, trunk extension; lateral bend toward the muscle's
// side), measured from the upright reference posture (0); arms are in metres, signed in that
// sense (> 0: the muscle's tension drives the DOF's positive way).
#include <array>
#include <cstddef>
#include <string_view>

#include "sim/muscle_table.hpp"

namespace stance::sim::mujoco {

constexpr std::size_t kMaxArmKnots = 20;

// Piecewise linear through evenly spaced knots; held at the end knots' values outside them.
struct MomentArmCurve {
  std::string_view abbrev;
  MuscleDof dof = MuscleDof::ankle_pf;
  double first_deg = 0.0;  // angle of the first knot
  double step_deg = 0.0;
  std::size_t knots = 0;
  std::array<double, kMaxArmKnots> arm_m{};
  double at(double angle_rad) const;
};

// The curve of `abbrev` (a seed 001 Table 2 abbreviation, sim/muscle_table.hpp) on `dof`, or
// nullptr where rung 2 keeps the arm constant: where the source has no curve for that action
// (quadratus lumborum), or where it contradicts the table's action (see moment_arms.cpp).
const MomentArmCurve* moment_arm_curve(std::string_view abbrev, MuscleDof dof);

// r(angle) / r(0) for one muscle action, looked up once so that the physics step spends a
// multiply, a floor and a lerp on it. Constant 1 where there is no curve.
class ArmRatio {
 public:
  ArmRatio() = default;
  // Throws std::logic_error when the curve's arm at the reference is zero (a ratio to nothing)
  // or 0 is not one of its knots.
  explicit ArmRatio(const MomentArmCurve& curve);
  double at(double angle_rad) const {
    if (last_ == 0) return 1.0;
    // In knots from the first: the reference (0) falls exactly on its knot, so the ratio
    // there is exactly 1.
    double u = angle_rad * inv_step_ + reference_knot_;
    u = u < 0.0 ? 0.0 : (u > static_cast<double>(last_) ? static_cast<double>(last_) : u);
    std::size_t i = static_cast<std::size_t>(u);
    if (i == last_) i = last_ - 1;
    const double f = u - static_cast<double>(i);
    return ratio_[i] + f * (ratio_[i + 1] - ratio_[i]);
  }

 private:
  double reference_knot_ = 0.0, inv_step_ = 0.0;
  std::size_t last_ = 0;  // index of the last knot; 0 = constant 1
  std::array<double, kMaxArmKnots> ratio_{};
};

}  // namespace stance::sim::mujoco
