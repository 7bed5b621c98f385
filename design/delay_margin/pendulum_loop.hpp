#pragma once
// Seed 002's single-DOF loop (002_3be28fffbd852206.txt §II.A, Fig. 1): an inverted pendulum
// pivoting about the ankle, regulated by a PD on the sway angle through a sensory-motor delay.
// Linearised about upright, with I the body's inertia *about the ankle* (§II.A: "body inertia
// about the ankle joint") and T the corrective ankle torque,
//   I theta'' = m g h theta - T(t - tau),   T = KP theta_f + KD theta_f',
// so the plant from torque to angle is P(s) = 1 / (I s^2 - m g h) (one right-half-plane pole at
// +sqrt(m g h / I)), the controller C(s) = KP + KD s, the delay e^{-s tau} and theta_f the angle
// after the optional feedback filter F. The loop transfer function is
//   L(s) = C(s) F(s) P(s) e^{-s tau},   with the sign convention that the closed loop is
//   1 + L = 0 (the torque opposes the sway).
// This file gives L(j w) without the delay; the delay only rotates it by -w tau.
#include <complex>
#include <optional>

#include "core/units.hpp"
#include "design/delay_margin/butterworth_response.hpp"

namespace stance::design::delay_margin {

struct PendulumParameters {  // seed 002 §II.A's typical adult male
  double mass_kg = 76.0;
  double inertia_kg_m2 = 66.0;  // about the ankle
  double com_height_m = 0.87;   // COM above the ankle
  double gravity_m_s2 = kGravity;

  double gravity_stiffness_n_m_per_rad() const { return mass_kg * gravity_m_s2 * com_height_m; }
};

struct PdGains {  // seed 002 §II.B / §III.A
  double kp_n_m_per_rad = 750.0;
  double kd_n_m_s_per_rad = 350.0;
};

class PendulumLoop {
 public:
  // `filter`: the feedback filter control/ runs (butterworth_response.hpp), or none.
  PendulumLoop(PendulumParameters pendulum, PdGains gains,
               std::optional<ButterworthResponse> filter = std::nullopt);

  // L(j w) without the delay, w >= 0 in rad/s.
  std::complex<double> open_loop(double w_rad_s) const;

  // A frequency above which |L(j w)| < 1 for certain: |F| <= 1 and
  // |C| / |I (j w)^2 - m g h| <= (KP + KD w) / (I w^2) < 1 once I w^2 > KP + KD w.
  double gain_below_one_beyond_rad_s() const;

  // Highest frequency the model holds at: the filter's Nyquist frequency, or none.
  std::optional<double> highest_frequency_rad_s() const;

  const PendulumParameters& pendulum() const { return pendulum_; }
  const PdGains& gains() const { return gains_; }
  const std::optional<ButterworthResponse>& filter() const { return filter_; }

 private:
  PendulumParameters pendulum_;
  PdGains gains_;
  std::optional<ButterworthResponse> filter_;
};

}  // namespace stance::design::delay_margin
