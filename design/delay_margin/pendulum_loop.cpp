#include "design/delay_margin/pendulum_loop.hpp"

#include <cmath>
#include <utility>

namespace stance::design::delay_margin {

PendulumLoop::PendulumLoop(PendulumParameters pendulum, PdGains gains,
                           std::optional<ButterworthResponse> filter)
    : pendulum_(pendulum), gains_(gains), filter_(std::move(filter)) {}

std::complex<double> PendulumLoop::open_loop(double w_rad_s) const {
  const std::complex<double> s(0.0, w_rad_s);
  const std::complex<double> controller = gains_.kp_n_m_per_rad + gains_.kd_n_m_s_per_rad * s;
  const std::complex<double> plant =
      1.0 / (pendulum_.inertia_kg_m2 * s * s - pendulum_.gravity_stiffness_n_m_per_rad());
  const std::complex<double> filter = filter_ ? filter_->at(w_rad_s) : 1.0;
  return controller * filter * plant;
}

double PendulumLoop::gain_below_one_beyond_rad_s() const {
  const double kp = gains_.kp_n_m_per_rad, kd = gains_.kd_n_m_s_per_rad;
  const double i = pendulum_.inertia_kg_m2;
  // Positive root of I w^2 - KD w - KP = 0.
  return (kd + std::sqrt(kd * kd + 4.0 * i * kp)) / (2.0 * i);
}

std::optional<double> PendulumLoop::highest_frequency_rad_s() const {
  if (!filter_) return std::nullopt;
  return filter_->nyquist_rad_s();
}

}  // namespace stance::design::delay_margin
