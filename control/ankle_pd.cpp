#include "control/ankle_pd.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace stance::control {

namespace {

// seed 002_3be28fffbd852206.txt §III.A: 3rd order, 10 Hz.
constexpr double kFilterCutoffHz = 10.0;

const AnklePdSettings& validated(const AnklePdSettings& s) {
  const auto gain = [](const char* key, double v) {
    if (!std::isfinite(v) || v < 0.0) {
      throw std::invalid_argument(std::string("AnklePd: ") + key + " = " + std::to_string(v) +
                                  " must be finite and >= 0");
    }
  };
  gain("kp_nm_per_rad", s.kp_nm_per_rad);
  gain("kd_nm_s_per_rad", s.kd_nm_s_per_rad);
  if (!(s.max_torque_nm > 0.0)) {
    throw std::invalid_argument("AnklePd: max_torque_nm = " + std::to_string(s.max_torque_nm) +
                                " must be > 0");
  }
  return s;
}

}  // namespace

AnklePd::AnklePd(const AnklePdSettings& settings) : settings_(validated(settings)) {
  if (settings_.butterworth) {
    angle_filter_.emplace(kFilterCutoffHz, settings_.rate_hz);
    rate_filter_.emplace(kFilterCutoffHz, settings_.rate_hz);
  }
}

void AnklePd::reset() {
  started_ = false;
  angle_ = rate_ = 0.0;
}

double AnklePd::step(double reference_rad, double angle_rad, double rate_rad_s) {
  if (!std::isfinite(reference_rad) || !std::isfinite(angle_rad) || !std::isfinite(rate_rad_s)) {
    return 0.0;
  }
  if (angle_filter_) {
    if (!started_) {
      angle_filter_->reset_to(angle_rad);
      rate_filter_->reset_to(rate_rad_s);
    }
    angle_ = angle_filter_->step(angle_rad);
    rate_ = rate_filter_->step(rate_rad_s);
  } else {
    angle_ = angle_rad;
    rate_ = rate_rad_s;
  }
  started_ = true;
  const double torque =
      settings_.kp_nm_per_rad * (reference_rad - angle_) - settings_.kd_nm_s_per_rad * rate_;
  return std::clamp(torque, -settings_.max_torque_nm, settings_.max_torque_nm);
}

}  // namespace stance::control
