#include "sim/upper_extremity.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace stance::sim {

UpperExtremityParams upper_extremity_params(const config::UpperExtremityModel& model) {
  UpperExtremityParams p;
  p.delay_s = model.delay_s;
  p.kp = model.kp_n_per_m;
  p.ki = model.ki_n_per_m_s;
  p.kd = model.kd_n_s_per_m;
  p.intrinsic_k = model.intrinsic_stiffness_n_per_m;
  p.intrinsic_b = model.intrinsic_damping_n_s_per_m;
  p.max_force_fraction_bw = model.force_cap_bw;
  return p;
}

UpperExtremity::UpperExtremity(const UpperExtremityParams& params, double body_weight_n,
                               double dt_s)
    : params_(params), dt_s_(dt_s) {
  if (!(dt_s > 0.0) || !(params.delay_s >= 0.0) || params.kp < 0.0 || params.ki < 0.0 ||
      params.kd < 0.0 || params.intrinsic_k < 0.0 || params.intrinsic_b < 0.0 ||
      !(params.activation_s > 0.0) || !(params.max_force_fraction_bw > 0.0) ||
      params.support_fraction_bw < 0.0 || !(params.target_follow_s > 0.0)) {
    throw std::invalid_argument(
        "simulated upper extremity: dt, activation, follow time and force cap must be > 0; "
        "delay, gains and support >= 0");
  }
  activation_alpha_ = 1.0 - std::exp(-dt_s_ / params_.activation_s);
  max_force_n_ = params.max_force_fraction_bw * body_weight_n;
  support_n_ = params.support_fraction_bw * body_weight_n;
  const auto steps = static_cast<std::size_t>(std::llround(params.delay_s / dt_s));
  delay_line_.assign(std::max<std::size_t>(steps, 1), Vec2{});
}

Vec2 UpperExtremity::step(Vec2 error, Vec2 error_rate, Vec2 cop_error) {
  // Voluntary PID (seed 000 eq 3) on the errors now; it acts after the delay.
  const Vec2 command{-(params_.kp * error.x + params_.ki * integral_.x + params_.kd * error_rate.x),
                     -(params_.kp * error.y + params_.ki * integral_.y + params_.kd * error_rate.y)};
  const Vec2 delayed = delay_line_[head_];
  delay_line_[head_] = command;
  head_ = (head_ + 1) % delay_line_.size();
  const double alpha = activation_alpha_;
  voluntary_.x += alpha * (delayed.x - voluntary_.x);
  voluntary_.y += alpha * (delayed.y - voluntary_.y);

  Vec2 f{voluntary_.x - params_.intrinsic_k * error.x - params_.intrinsic_b * error_rate.x,
         voluntary_.y - params_.intrinsic_k * error.y - params_.intrinsic_b * error_rate.y};
  const double magnitude = std::hypot(f.x, f.y);
  const bool saturated = magnitude > max_force_n_;
  if (saturated) {
    f.x *= max_force_n_ / magnitude;
    f.y *= max_force_n_ / magnitude;
  }
  // Integrate unless saturated in the direction the error pushes (anti-windup), and never
  // let the integral alone ask for more than the arms can give.
  const double limit = params_.ki > 0.0 ? max_force_n_ / params_.ki : 0.0;
  const auto integrate = [&](double& i, double e, double fi, double steady) {
    if (saturated && e * fi < 0.0) return;  // f opposes e: more integral would push harder
    i = std::clamp(i + (e - (i - steady) / params_.leak_s) * dt_s_, -limit, limit);
  };
  integrate(integral_.x, cop_error.x, f.x, steady_integral_.x);
  integrate(integral_.y, cop_error.y, f.y, steady_integral_.y);
  force_ = f;
  return f;
}

void UpperExtremity::set_steady(Vec2 force, Vec2 error) {
  const double magnitude = std::hypot(force.x, force.y);
  if (magnitude > max_force_n_) {
    force.x *= max_force_n_ / magnitude;
    force.y *= max_force_n_ / magnitude;
  }
  // At rest: force = voluntary - K_int e, voluntary = -(Kp e + Ki I).
  const Vec2 voluntary{force.x + params_.intrinsic_k * error.x,
                       force.y + params_.intrinsic_k * error.y};
  steady_integral_ = params_.ki > 0.0
                         ? Vec2{-(voluntary.x + params_.kp * error.x) / params_.ki,
                                -(voluntary.y + params_.kp * error.y) / params_.ki}
                         : Vec2{};
}

void UpperExtremity::hold(Vec2 force, Vec2 error) {
  set_steady(force, error);
  integral_ = steady_integral_;
  const Vec2 voluntary{-(params_.kp * error.x + params_.ki * integral_.x),
                       -(params_.kp * error.y + params_.ki * integral_.y)};
  std::fill(delay_line_.begin(), delay_line_.end(), voluntary);
  voluntary_ = voluntary;
  force_ = {voluntary.x - params_.intrinsic_k * error.x, voluntary.y - params_.intrinsic_k * error.y};
}

}  // namespace stance::sim
