#include "control/pd_gravity.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace stance::control {

namespace {

const PdGravitySettings& validated(const PdGravitySettings& s) {
  const auto gain = [](const char* key, double v) {
    if (!std::isfinite(v) || v < 0.0) {
      throw std::invalid_argument(std::string("PdGravity: ") + key + " = " + std::to_string(v) +
                                  " must be finite and >= 0");
    }
  };
  gain("kp_nm_per_rad", s.kp_nm_per_rad);
  gain("kd_nm_s_per_rad", s.kd_nm_s_per_rad);
  bool any = false;
  for (const bool a : s.active) any = any || a;
  if (!any) throw std::invalid_argument("PdGravity: no active DOF");
  return s;
}

}  // namespace

PdGravity::PdGravity(const config::Profile& profile, const PdGravitySettings& settings)
    : settings_(validated(settings)),
      body_(profile.subject.mass_kg, profile.subject.height_m),
      allocation_(profile.muscles, settings.floor_us) {}

const PdGravityOutput& PdGravity::compute(const JointVector& reference,
                                          const JointSample& measured) {
  const JointVector g = body_.gravity_moments_on(measured.angle, settings_.active);
  for (std::size_t k = 0; k < kJointCount; ++k) {
    if (!settings_.active[k]) {
      out_.pd_nm[k] = out_.gravity_nm[k] = out_.desired_nm[k] = 0.0;
      continue;
    }
    out_.pd_nm[k] = settings_.kp_nm_per_rad * (reference[k] - measured.angle[k]) -
                    settings_.kd_nm_s_per_rad * measured.velocity[k];
    out_.gravity_nm[k] = g[k];
    out_.desired_nm[k] = out_.pd_nm[k] + g[k];
  }
  out_.allocation = &allocation_.allocate(out_.desired_nm, settings_.active);
  return out_;
}

}  // namespace stance::control
