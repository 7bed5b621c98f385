#include "sim/coronal.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/units.hpp"
#include "sim/joint_moments.hpp"

namespace stance::sim {

namespace {

// Central differences on the closed-form linkage; 1e-4 rad keeps truncation and round-off
// both near 1e-9 for these metre-sized lengths.
constexpr double kStep = 1e-4;

constexpr std::size_t kFields = 17;
using Flat = std::array<double, kFields>;

Flat flatten(const CoronalPose& p) {
  return {p.hip_l.h,     p.hip_l.v,     p.hip_r.h,     p.hip_r.v,    p.leg_com_l.h, p.leg_com_l.v,
          p.leg_com_r.h, p.leg_com_r.v, p.hat_com.h,   p.hat_com.v,  p.shoulder.h,  p.shoulder.v,
          p.waist.h,     p.waist.v,     p.tilt_l,      p.tilt_r,     p.pelvis};
}

CoronalPose unflatten(const Flat& f) {
  CoronalPose p;
  p.hip_l = {f[0], f[1]};
  p.hip_r = {f[2], f[3]};
  p.leg_com_l = {f[4], f[5]};
  p.leg_com_r = {f[6], f[7]};
  p.hat_com = {f[8], f[9]};
  p.shoulder = {f[10], f[11]};
  p.waist = {f[12], f[13]};
  p.tilt_l = f[14];
  p.tilt_r = f[15];
  p.pelvis = f[16];
  return p;
}

}  // namespace

CoronalModel::CoronalModel(const Anthropometry& a, double y_left_ankle, double y_right_ankle,
                           double waist_above_hip)
    : ankle_z_(a.ankle_z),
      y_l_(y_left_ankle),
      y_r_(y_right_ankle),
      leg_length_(a.leg_length),
      hip_separation_(a.hip_joint_separation),
      leg_mass_(a.leg_mass),
      leg_com_(a.leg_com),
      leg_inertia_(a.leg_inertia_com),
      hat_mass_(a.hat_mass),
      hat_com_(a.hat_com),
      // The HAT's coronal inertia is taken equal to its sagittal one (Winter gives one radius
      // of gyration; arms held forward on the walker make the two similar).
      hat_inertia_(a.hat_inertia_com),
      shoulder_(a.shoulder_above_hip),
      waist_(waist_above_hip) {
  const double stance = y_l_ - y_r_;
  if (!(stance > 0.0) || std::abs(stance - hip_separation_) > 0.5 * leg_length_) {
    throw std::invalid_argument("simulated subject: ankles at y = " + std::to_string(y_l_) +
                                " / " + std::to_string(y_r_) +
                                " m cannot carry hips " + std::to_string(hip_separation_) +
                                " m apart (left must be > right, stance near hip width)");
  }
  // Upright: pelvis level, hips symmetric about the midpoint of the ankles.
  const double mid = 0.5 * (y_l_ + y_r_);
  tilt_l0_ = std::asin((mid + 0.5 * hip_separation_ - y_l_) / leg_length_);
  upright_ = solve_pose(0.0);
  tilt_r0_ = upright_.tilt_r;
  pelvis0_ = upright_.pelvis;
}

namespace {
// Bit-pattern equality: the memo must not merge -0.0 with 0.0 (nor treat NaN as unequal).
bool same_bits(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}
}  // namespace

CoronalPose CoronalModel::pose(double sway) const {
  if (linkage_cache_.valid && same_bits(sway, linkage_cache_.sway)) return linkage_cache_.d.p;
  if (same_bits(sway, 0.0)) return upright_;
  // A standing step asks for the derivatives at this sway too (hip angles, dynamics): solve
  // them now, once.
  return derivatives(sway).p;
}

CoronalPose CoronalModel::solve_pose(double sway) const {
  CoronalPose p;
  p.tilt_l = tilt_l0_ + sway;
  const PlaneVec ankle_l{y_l_, ankle_z_};
  const PlaneVec ankle_r{y_r_, ankle_z_};
  const PlaneVec up_l{std::sin(p.tilt_l), std::cos(p.tilt_l)};
  p.hip_l = ankle_l + leg_length_ * up_l;
  // Right hip: on the circle of leg length about the right ankle and of hip separation about
  // the left hip, the upper of the two intersections.
  const PlaneVec to_hip = p.hip_l - ankle_r;
  const double d = std::sqrt(dot(to_hip, to_hip));
  const double along = (leg_length_ * leg_length_ - hip_separation_ * hip_separation_ + d * d) /
                       (2.0 * d);
  const double off = std::sqrt(std::max(0.0, leg_length_ * leg_length_ - along * along));
  const PlaneVec e = (1.0 / d) * to_hip;
  const PlaneVec perp{-e.v, e.h};
  const PlaneVec base = ankle_r + along * e;
  const PlaneVec c1 = base + off * perp;
  const PlaneVec c2 = base - off * perp;
  p.hip_r = c1.v >= c2.v ? c1 : c2;
  const PlaneVec up_r = (1.0 / leg_length_) * (p.hip_r - ankle_r);
  p.tilt_r = std::atan2(up_r.h, up_r.v);
  p.leg_com_l = ankle_l + leg_com_ * up_l;
  p.leg_com_r = ankle_r + leg_com_ * up_r;
  const PlaneVec across = p.hip_l - p.hip_r;
  p.pelvis = std::atan2(across.v, across.h);
  const PlaneVec up_hat{-std::sin(p.pelvis), std::cos(p.pelvis)};
  const PlaneVec mid = 0.5 * (p.hip_l + p.hip_r);
  p.hat_com = mid + hat_com_ * up_hat;
  p.shoulder = mid + shoulder_ * up_hat;
  p.waist = mid + waist_ * up_hat;
  return p;
}

const CoronalModel::Derivs& CoronalModel::derivatives(double sway) const {
  LinkageCache& c = linkage_cache_;
  if (c.valid && same_bits(sway, c.sway)) return c.d;
  const Flat lo = flatten(solve_pose(sway - kStep));
  const Flat mid = flatten(same_bits(sway, 0.0) ? upright_ : solve_pose(sway));
  const Flat hi = flatten(solve_pose(sway + kStep));
  Flat d1{}, d2{};
  for (std::size_t i = 0; i < kFields; ++i) {
    d1[i] = (hi[i] - lo[i]) / (2.0 * kStep);
    d2[i] = (hi[i] - 2.0 * mid[i] + lo[i]) / (kStep * kStep);
  }
  c.d = {unflatten(mid), unflatten(d1), unflatten(d2)};
  c.sway = sway;
  c.valid = true;
  return c.d;
}

CoronalResult CoronalModel::evaluate(const CoronalState& s, const CoronalLoads& loads) const {
  const Derivs& d = derivatives(s.sway);
  const CoronalPose& p = d.p;
  const double rate = s.sway_rate;

  // Bodies: leg L, leg R (rotating about -x as they tilt), HAT (rotating with the pelvis).
  struct Body {
    double mass, inertia;
    PlaneVec r, j, jj;           // position and its derivatives in sway
    double w, ww;                // rotation about +x, its derivatives in sway
  };
  const std::array<Body, 3> bodies{{
      {leg_mass_, leg_inertia_, p.leg_com_l, d.d1.leg_com_l, d.d2.leg_com_l, -d.d1.tilt_l,
       -d.d2.tilt_l},
      {leg_mass_, leg_inertia_, p.leg_com_r, d.d1.leg_com_r, d.d2.leg_com_r, -d.d1.tilt_r,
       -d.d2.tilt_r},
      {hat_mass_, hat_inertia_, p.hat_com, d.d1.hat_com, d.d2.hat_com, d.d1.pelvis, d.d2.pelvis},
  }};

  double mass_matrix = 0.0, velocity_terms = 0.0, potential_slope = 0.0;
  for (const Body& b : bodies) {
    mass_matrix += b.mass * dot(b.j, b.j) + b.inertia * b.w * b.w;
    velocity_terms += (b.mass * dot(b.j, b.jj) + b.inertia * b.w * b.ww) * rate * rate;
    potential_slope += b.mass * kGravity * b.j.v;
  }

  const double tilt_l_rate = rate;  // d tilt_l / d sway = 1
  const double tilt_r_rate = d.d1.tilt_r * rate;
  CoronalResult out;
  // Passive inversion/eversion moments on each leg's tilt (generalised), and as moments about
  // +x on the leg (a tilt toward +y is a rotation about -x).
  const double ankle_tilt_l = passive_ankle_coronal(p.tilt_l - tilt_l0_, tilt_l_rate);
  const double ankle_tilt_r = passive_ankle_coronal(p.tilt_r - tilt_r0_, tilt_r_rate);
  out.ankle_moment_l = -ankle_tilt_l;
  out.ankle_moment_r = -ankle_tilt_r;

  // Virtual work: abduction angles are ab_L = -(dpelvis + dtilt_l), ab_R = dpelvis + dtilt_r.
  double generalised = ankle_tilt_l + ankle_tilt_r * d.d1.tilt_r;
  generalised += loads.hip_abd_l * -(d.d1.pelvis + 1.0);
  generalised += loads.hip_abd_r * (d.d1.pelvis + d.d1.tilt_r);
  generalised += dot(loads.shoulder_force, d.d1.shoulder) + dot(loads.waist_force, d.d1.waist);

  out.sway_accel = (generalised - potential_slope - velocity_terms) / mass_matrix;

  for (const Body& b : bodies) {
    const PlaneVec acc = out.sway_accel * b.j + (rate * rate) * b.jj;
    const double alpha = b.w * out.sway_accel + b.ww * rate * rate;
    out.momentum_rate = out.momentum_rate + b.mass * acc;
    out.angular_momentum_rate += b.mass * cross(b.r, acc) + b.inertia * alpha;
    out.gravity_moment += cross(b.r, PlaneVec{0.0, -b.mass * kGravity});
  }
  out.external_moment =
      cross(p.shoulder, loads.shoulder_force) + cross(p.waist, loads.waist_force);
  return out;
}

HipAbduction CoronalModel::hip_abduction(const CoronalState& s) const {
  const Derivs& d = derivatives(s.sway);
  HipAbduction h;
  h.left = -((d.p.pelvis - pelvis0_) + (d.p.tilt_l - tilt_l0_));
  h.right = (d.p.pelvis - pelvis0_) + (d.p.tilt_r - tilt_r0_);
  h.left_rate = -(d.d1.pelvis + 1.0) * s.sway_rate;
  h.right_rate = (d.d1.pelvis + d.d1.tilt_r) * s.sway_rate;
  return h;
}

PlaneVec CoronalModel::moving_com(const CoronalState& s) const {
  const CoronalPose p = pose(s.sway);
  return (1.0 / moving_mass()) *
         (leg_mass_ * p.leg_com_l + leg_mass_ * p.leg_com_r + hat_mass_ * p.hat_com);
}

PlaneVec CoronalModel::com_jacobian(double sway) const {
  const Derivs& d = derivatives(sway);
  return (1.0 / moving_mass()) *
         (leg_mass_ * d.d1.leg_com_l + leg_mass_ * d.d1.leg_com_r + hat_mass_ * d.d1.hat_com);
}

PlaneVec CoronalModel::moving_com_velocity(const CoronalState& s) const {
  return s.sway_rate * com_jacobian(s.sway);
}

PlaneVec CoronalModel::shoulder_jacobian(double sway) const {
  return derivatives(sway).d1.shoulder;
}

}  // namespace stance::sim
