#include "design/identify/fit_parameters.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace stance::design::identify {

FitSelection parse_fit_selection(const std::string& text) {
  FitSelection s;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    const std::string item = text.substr(start, comma - start);
    if (item == "ue") {
      s.ue = true;
    } else if (item == "strength") {
      s.strength = true;
    } else if (item.rfind("strength.", 0) == 0 && item.size() > 9) {
      s.strength_groups.push_back(item.substr(9));
    } else {
      throw IdentifyError(fmt::format(
          "--fit: unknown parameter set '{}' (known: ue, strength, strength.<muscle group>)", item));
    }
    start = comma + 1;
  }
  return s;
}

std::string muscle_group_of(const std::string& muscle_name) {
  const std::size_t first = muscle_name.find('_');
  if (first == std::string::npos) return muscle_name;
  const std::size_t second = muscle_name.find('_', first + 1);
  return muscle_name.substr(first + 1, second == std::string::npos ? std::string::npos : second - first - 1);
}

ParameterChoice choose_parameters(const FitSelection& selection, const config::Profile& subject,
                                  const RecordedSession& session,
                                  const config::ModelBounds& bounds) {
  ParameterChoice c;
  const auto bound = [](const config::ModelBound& b) { return Bound{b.min, b.max}; };
  const config::UpperExtremityModel& ue = subject.upper_extremity;
  if (selection.ue) {
    c.fit_delay = true;
    c.delay_bound = bound(bounds.delay_s);
    c.parameters.push_back({"upper_extremity.kp_n_per_m", ParameterKind::kp, "", ue.kp_n_per_m, bound(bounds.kp_n_per_m)});
    c.parameters.push_back({"upper_extremity.ki_n_per_m_s", ParameterKind::ki, "", ue.ki_n_per_m_s, bound(bounds.ki_n_per_m_s)});
    c.parameters.push_back({"upper_extremity.kd_n_s_per_m", ParameterKind::kd, "", ue.kd_n_s_per_m, bound(bounds.kd_n_s_per_m)});
    c.parameters.push_back({"upper_extremity.intrinsic_stiffness_n_per_m", ParameterKind::intrinsic_k, "",
                            ue.intrinsic_stiffness_n_per_m, bound(bounds.intrinsic_stiffness_n_per_m)});
    c.parameters.push_back({"upper_extremity.intrinsic_damping_n_s_per_m", ParameterKind::intrinsic_b, "",
                            ue.intrinsic_damping_n_s_per_m, bound(bounds.intrinsic_damping_n_s_per_m)});
    // The cap only shapes the force when the arms reach it (within 5 %).
    double peak = 0.0;
    for (std::size_t i : session.fit_rows) {
      peak = std::max(peak, std::hypot(session.columns.walker_x_n[i], session.columns.walker_y_n[i]));
    }
    const double cap_n = ue.force_cap_bw * subject.subject.weight_n();
    if (peak >= 0.95 * cap_n) {
      c.parameters.push_back({"upper_extremity.force_cap_bw", ParameterKind::force_cap_bw, "",
                              ue.force_cap_bw, bound(bounds.force_cap_bw)});
    } else {
      c.notes.push_back(fmt::format(
          "upper_extremity.force_cap_bw not fitted: the recording's horizontal walker force peaks "
          "at {:.1f} N, below the cap's {:.1f} N",
          peak, cap_n));
    }
  }
  if (selection.strength || !selection.strength_groups.empty()) {
    std::vector<std::string> groups;
    for (const config::Muscle& m : subject.muscles) {
      const std::string g = muscle_group_of(m.name);
      if (std::find(groups.begin(), groups.end(), g) == groups.end()) groups.push_back(g);
    }
    for (const std::string& g : selection.strength_groups) {
      if (std::find(groups.begin(), groups.end(), g) == groups.end()) {
        throw IdentifyError(fmt::format("--fit: strength.{}: subject {} has no muscle of group '{}'",
                                        g, subject.subject.name, g));
      }
    }
    for (const std::string& g : groups) {
      const bool named = std::find(selection.strength_groups.begin(), selection.strength_groups.end(), g) !=
                         selection.strength_groups.end();
      double lo = INFINITY, hi = -INFINITY, scale_sum = 0.0;
      int count = 0;
      bool controlled = false;
      const config::ModelBound* b = nullptr;
      for (std::size_t m = 0; m < subject.muscles.size(); ++m) {
        if (muscle_group_of(subject.muscles[m].name) != g) continue;
        scale_sum += subject.muscles[m].strength_scale;
        ++count;
        controlled = controlled || subject.muscles[m].function == config::MuscleFunction::controlled;
        b = &bounds.strength_bound(subject.muscles[m].name);
        for (std::size_t i : session.fit_rows) {
          lo = std::min(lo, session.columns.pw_us[m][i]);
          hi = std::max(hi, session.columns.pw_us[m][i]);
        }
      }
      if (!named && !selection.strength) continue;
      if (!named && !controlled) {
        c.notes.push_back(fmt::format(
            "strength_scale.{} not fitted: postural (the controller does not modulate it)", g));
      } else if (hi > lo) {
        c.parameters.push_back({"strength_scale." + g, ParameterKind::strength, g, scale_sum / count, bound(*b)});
      } else {
        c.notes.push_back(fmt::format(
            "strength_scale.{} not fitted: its PW is {} us throughout the fitted rows (not excited)", g, lo));
      }
    }
  }
  return c;
}

void apply_parameter(const FitParameter& p, double value, config::Profile& profile) {
  config::UpperExtremityModel& ue = profile.upper_extremity;
  switch (p.kind) {
    case ParameterKind::kp: ue.kp_n_per_m = value; return;
    case ParameterKind::ki: ue.ki_n_per_m_s = value; return;
    case ParameterKind::kd: ue.kd_n_s_per_m = value; return;
    case ParameterKind::intrinsic_k: ue.intrinsic_stiffness_n_per_m = value; return;
    case ParameterKind::intrinsic_b: ue.intrinsic_damping_n_s_per_m = value; return;
    case ParameterKind::force_cap_bw: ue.force_cap_bw = value; return;
    case ParameterKind::strength:
      for (config::Muscle& m : profile.muscles) {
        if (muscle_group_of(m.name) == p.group) m.strength_scale = value;
      }
      return;
  }
}

}  // namespace stance::design::identify
