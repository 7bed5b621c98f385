#include "states/supervisor_config.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/units.hpp"

namespace stance::states {

namespace {

Nanos ramp_duration(double seconds, const char* key) {
  // A ramp exists to avoid a step in stimulation; zero or negative would be one.
  if (!std::isfinite(seconds) || seconds <= 0.0) {
    throw std::invalid_argument(std::string("supervisor config: control.") + key + " = " +
                                std::to_string(seconds) + ": must be a finite time > 0 s");
  }
  return from_seconds(seconds);
}

}  // namespace

std::size_t SupervisorConfig::muscle_count() const {
  return posture_baseline_us.empty() ? 0 : posture_baseline_us.front().size();
}

std::size_t SupervisorConfig::find_posture(std::string_view name) const {
  for (std::size_t i = 0; i < posture_names.size(); ++i) {
    if (posture_names[i] == name) return i;
  }
  return posture_names.size();
}

std::string SupervisorConfig::known_postures() const {
  std::string s;
  for (const auto& n : posture_names) {
    if (!s.empty()) s += ", ";
    s += n;
  }
  return s;
}

double SupervisorConfig::pull_pct_bw(PullDirection d) const {
  switch (d) {
    case PullDirection::fo: return pulls.fo_pct_bw;
    case PullDirection::ba: return pulls.ba_pct_bw;
    case PullDirection::ri: return pulls.ri_pct_bw;
    case PullDirection::le: return pulls.le_pct_bw;
  }
  return 0.0;
}

SupervisorConfig make_supervisor_config(const config::Profile& profile) {
  SupervisorConfig c;
  if (profile.muscles.empty()) {
    throw std::invalid_argument("supervisor config: profile has no muscles");
  }
  if (!std::isfinite(profile.subject.mass_kg) || profile.subject.mass_kg <= 0.0) {
    throw std::invalid_argument("supervisor config: subject.mass_kg = " +
                                std::to_string(profile.subject.mass_kg) + ": must be > 0 kg");
  }

  // Searched here rather than with Profile::erect_index(): that lives in config/'s .cpp,
  // and the supervisor depends only on the profile's shape.
  bool have_erect = false;
  double largest_tolerance_mm = 0.0;
  for (std::size_t i = 0; i < profile.postures.size(); ++i) {
    const config::Posture& p = profile.postures[i];
    if (c.find_posture(p.name) != c.posture_names.size()) {
      throw std::invalid_argument("supervisor config: posture '" + p.name + "' is listed twice");
    }
    if (!p.leaning()) {
      c.erect_index = i;
      have_erect = true;
    }
    c.posture_names.push_back(p.name);
    c.posture_target_mm.push_back({p.target_x_mm, p.target_y_mm});
    c.posture_tolerance_mm.push_back(p.tolerance_mm);
    largest_tolerance_mm = std::max(largest_tolerance_mm, p.tolerance_mm);

    std::vector<double> baseline;
    baseline.reserve(profile.muscles.size());
    for (const config::Muscle& m : profile.muscles) {
      const int pw = p.leaning() && m.lean_p_norm_us ? *m.lean_p_norm_us : m.p_norm_us;
      baseline.push_back(static_cast<double>(pw));
    }
    c.posture_baseline_us.push_back(std::move(baseline));
  }
  if (!have_erect) {
    throw std::invalid_argument("supervisor config: profile has no 'erect' posture");
  }

  c.sit_to_stand = ramp_duration(profile.control.sit_to_stand_s, "sit_to_stand_s");
  c.stand_to_sit = ramp_duration(profile.control.stand_to_sit_s, "stand_to_sit_s");
  c.posture_change = ramp_duration(profile.control.posture_change_s, "posture_change_s");
  c.initial_controller = profile.control.mode;

  c.weight_n = profile.subject.mass_kg * kGravity;
  c.pulls = profile.pulls;
  c.disturbance_walker_change_n =
      SupervisorDefaults::disturbance_walker_pct_bw / 100.0 * c.weight_n;
  // Quiet sway inside a wide target circle must not read as a disturbance.
  c.disturbance_cop_error_mm =
      std::max(SupervisorDefaults::disturbance_cop_error_mm, 2.0 * largest_tolerance_mm);
  return c;
}

}  // namespace stance::states
