#include "sim/sagittal.hpp"

#include <bit>
#include <cmath>
#include <cstdint>

#include "core/units.hpp"

namespace stance::sim {

SagittalModel::SagittalModel(const Anthropometry& a, double waist_above_hip)
    : ankle_z_(a.ankle_z),
      leg_length_(a.leg_length),
      legs_mass_(2.0 * a.leg_mass),
      legs_com_(a.leg_com),
      legs_inertia_ankle_(2.0 * (a.leg_inertia_com + a.leg_mass * a.leg_com * a.leg_com)),
      hat_mass_(a.hat_mass),
      hat_com_(a.hat_com),
      hat_inertia_com_(a.hat_inertia_com),
      shoulder_(a.shoulder_above_hip),
      waist_(waist_above_hip) {}

SagittalModel::SinCos SagittalModel::trig(TrigMemo& memo, double angle) {
  if (!memo.valid ||
      std::bit_cast<std::uint64_t>(angle) != std::bit_cast<std::uint64_t>(memo.angle)) {
    memo.value = {std::sin(angle), std::cos(angle)};
    memo.angle = angle;
    memo.valid = true;
  }
  return memo.value;
}

SagittalAccel SagittalModel::accelerations(const SagittalState& s,
                                           const SagittalLoads& loads) const {
  // Lagrange's equations of the double pendulum, inverted (angles from the upward vertical).
  const SinCos relative = trig(relative_memo_, s.leg - s.hat);
  const double c12 = relative.cos;
  const double s12 = relative.sin;
  const double coupling = hat_mass_ * leg_length_ * hat_com_;
  const double m11 = legs_inertia_ankle_ + hat_mass_ * leg_length_ * leg_length_;
  const double m12 = coupling * c12;
  const double m22 = hat_inertia_com_ + hat_mass_ * hat_com_ * hat_com_;

  double g_leg = 0.0, g_hat = 0.0;
  gravity(s, g_leg, g_hat);
  double f_leg = loads.ankle_torque - loads.hip_torque;
  double f_hat = loads.hip_torque;
  double q_leg = 0.0, q_hat = 0.0;
  generalised(s, shoulder_, loads.shoulder_force, q_leg, q_hat);
  f_leg += q_leg;
  f_hat += q_hat;
  generalised(s, waist_, loads.waist_force, q_leg, q_hat);
  f_leg += q_leg;
  f_hat += q_hat;

  const double r1 = g_leg + f_leg - coupling * s12 * s.hat_rate * s.hat_rate;
  const double r2 = g_hat + f_hat + coupling * s12 * s.leg_rate * s.leg_rate;
  const double det = m11 * m22 - m12 * m12;
  return {(m22 * r1 - m12 * r2) / det, (m11 * r2 - m12 * r1) / det};
}

PlaneVec SagittalModel::leg_com(const SagittalState& s) const {
  return {legs_com_ * leg_trig(s.leg).sin, ankle_z_ + legs_com_ * leg_trig(s.leg).cos};
}

PlaneVec SagittalModel::hip(const SagittalState& s) const {
  return {leg_length_ * leg_trig(s.leg).sin, ankle_z_ + leg_length_ * leg_trig(s.leg).cos};
}

PlaneVec SagittalModel::hat_com(const SagittalState& s) const {
  return hip(s) + PlaneVec{hat_com_ * hat_trig(s.hat).sin, hat_com_ * hat_trig(s.hat).cos};
}

PlaneVec SagittalModel::shoulder(const SagittalState& s) const {
  return hip(s) + PlaneVec{shoulder_ * hat_trig(s.hat).sin, shoulder_ * hat_trig(s.hat).cos};
}

PlaneVec SagittalModel::waist(const SagittalState& s) const {
  return hip(s) + PlaneVec{waist_ * hat_trig(s.hat).sin, waist_ * hat_trig(s.hat).cos};
}

PlaneVec SagittalModel::moving_com(const SagittalState& s) const {
  return (1.0 / moving_mass()) * (legs_mass_ * leg_com(s) + hat_mass_ * hat_com(s));
}

PlaneVec SagittalModel::moving_com_velocity(const SagittalState& s) const {
  const PlaneVec leg_v{legs_com_ * leg_trig(s.leg).cos * s.leg_rate,
                       -legs_com_ * leg_trig(s.leg).sin * s.leg_rate};
  const PlaneVec hip_v{leg_length_ * leg_trig(s.leg).cos * s.leg_rate,
                       -leg_length_ * leg_trig(s.leg).sin * s.leg_rate};
  const PlaneVec hat_v = hip_v + PlaneVec{hat_com_ * hat_trig(s.hat).cos * s.hat_rate,
                                          -hat_com_ * hat_trig(s.hat).sin * s.hat_rate};
  return (1.0 / moving_mass()) * (legs_mass_ * leg_v + hat_mass_ * hat_v);
}

PlaneVec SagittalModel::momentum_rate(const SagittalState& s, const SagittalAccel& acc) const {
  const auto point_acc = [](double r, SinCos angle, double rate, double ddot) {
    return PlaneVec{r * (angle.cos * ddot - angle.sin * rate * rate),
                    -r * (angle.sin * ddot + angle.cos * rate * rate)};
  };
  const SinCos leg = leg_trig(s.leg);
  const SinCos hat = hat_trig(s.hat);
  const PlaneVec leg_a = point_acc(legs_com_, leg, s.leg_rate, acc.leg);
  const PlaneVec hat_a = point_acc(leg_length_, leg, s.leg_rate, acc.leg) +
                         point_acc(hat_com_, hat, s.hat_rate, acc.hat);
  return legs_mass_ * leg_a + hat_mass_ * hat_a;
}

void SagittalModel::generalised(const SagittalState& s, double above_hip, PlaneVec force,
                                double& on_leg, double& on_hat) const {
  on_leg = leg_length_ * (leg_trig(s.leg).cos * force.h - leg_trig(s.leg).sin * force.v);
  on_hat = above_hip * (hat_trig(s.hat).cos * force.h - hat_trig(s.hat).sin * force.v);
}

void SagittalModel::gravity(const SagittalState& s, double& on_leg, double& on_hat) const {
  on_leg = (legs_mass_ * legs_com_ + hat_mass_ * leg_length_) * kGravity * leg_trig(s.leg).sin;
  on_hat = hat_mass_ * hat_com_ * kGravity * hat_trig(s.hat).sin;
}

double SagittalModel::energy(const SagittalState& s) const {
  const double m11 = legs_inertia_ankle_ + hat_mass_ * leg_length_ * leg_length_;
  const double m12 = hat_mass_ * leg_length_ * hat_com_ * trig(relative_memo_, s.leg - s.hat).cos;
  const double m22 = hat_inertia_com_ + hat_mass_ * hat_com_ * hat_com_;
  const double kinetic = 0.5 * (m11 * s.leg_rate * s.leg_rate +
                                2.0 * m12 * s.leg_rate * s.hat_rate +
                                m22 * s.hat_rate * s.hat_rate);
  const double potential =
      kGravity * (legs_mass_ * leg_com(s).v + hat_mass_ * hat_com(s).v);
  return kinetic + potential;
}

}  // namespace stance::sim
