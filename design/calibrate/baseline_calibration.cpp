#include "design/calibrate/baseline_calibration.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace stance::design {
namespace {

std::vector<std::string> stimulated_groups(const config::Profile& profile) {
  std::vector<std::string> groups;
  for (const config::Muscle& m : profile.muscles) {
    const bool stimulated = m.p_norm_us > 0 || m.lean_p_norm_us.value_or(0) > 0;
    const std::string g = group_of(m.name);
    if (stimulated && std::find(groups.begin(), groups.end(), g) == groups.end()) {
      groups.push_back(g);
    }
  }
  return groups;
}

// 1 +- step, 1 +- 2 step, ... inside [lo, hi]; below 1 first at equal distance (a weaker
// muscle than the population value is the commoner finding after SCI: disuse atrophy).
std::vector<double> scales_by_distance(double step, double lo, double hi) {
  // Rounded to 1e-9 so that 1 - 6 x 0.05 is written as 0.7, not 0.69999999999999996.
  const auto round9 = [](double v) { return std::round(v * 1e9) / 1e9; };
  std::vector<double> out;
  for (int k = 1;; ++k) {
    const double down = round9(1.0 - k * step), up = round9(1.0 + k * step);
    const bool down_ok = down >= lo - 1e-12, up_ok = up <= hi + 1e-12;
    if (!down_ok && !up_ok) break;
    if (down_ok) out.push_back(down);
    if (up_ok) out.push_back(up);
  }
  return out;
}

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const std::string& x : v) s += (s.empty() ? "" : "+") + x;
  return s;
}

}  // namespace

std::string group_of(const std::string& muscle_name) {
  if (muscle_name.size() < 3 || muscle_name[1] != '_') {
    throw std::invalid_argument("muscle name '" + muscle_name + "' is not <side>_<abbrev>[_n]");
  }
  const std::string rest = muscle_name.substr(2);
  return rest.substr(0, rest.find('_'));
}

config::Profile with_group_scale(const config::Profile& profile,
                                 const std::vector<std::string>& groups, double scale) {
  config::Profile p = profile;
  for (config::Muscle& m : p.muscles) {
    if (std::find(groups.begin(), groups.end(), group_of(m.name)) != groups.end()) {
      m.strength_scale = scale;
    }
  }
  return p;
}

CalibrationResult calibrate_baseline(const config::Profile& profile,
                                     const std::vector<std::string>& postures,
                                     const CalibrationOptions& o) {
  if (!(o.step > 0.0) || !(o.scale_min > 0.0) || !(o.scale_min <= 1.0) || !(o.scale_max >= 1.0)) {
    throw std::invalid_argument("calibration: step must be > 0 and the scale bounds around 1");
  }
  const auto say = [&](const std::string& s) {
    if (o.progress) o.progress(s);
  };
  CalibrationResult result;
  result.before = check_baseline_standing(profile, postures, o.standing);
  ++result.evaluations;
  if (all_passed(result.before)) {
    result.needed = false;
    result.found = true;
    result.after = result.before;
    return result;
  }

  std::vector<std::string> groups = o.groups.empty() ? stimulated_groups(profile) : o.groups;
  std::vector<std::vector<std::string>> candidates;
  for (const std::string& g : groups) candidates.push_back({g});
  const std::vector<double> scales = scales_by_distance(o.step, o.scale_min, o.scale_max);

  // Best = smallest |scale - 1|; ties keep the earlier candidate (the profile's order).
  const auto search = [&](const std::vector<std::vector<std::string>>& sets) {
    double best_distance = INFINITY;
    for (const std::vector<std::string>& set : sets) {
      for (double s : scales) {
        if (std::abs(s - 1.0) >= best_distance) break;
        const std::vector<PostureStanding> r =
            check_baseline_standing(with_group_scale(profile, set, s), postures, o.standing);
        ++result.evaluations;
        say(fmt::format("{} x {:.2f}: {}", join(set), s, all_passed(r) ? "stands" : "does not"));
        if (all_passed(r)) {
          best_distance = std::abs(s - 1.0);
          result.found = true;
          result.groups = set;
          result.scale = s;
          result.after = r;
          break;
        }
      }
    }
  };
  search(candidates);
  if (!result.found && o.try_pairs) {
    std::vector<std::vector<std::string>> pairs;
    for (std::size_t i = 0; i < groups.size(); ++i) {
      for (std::size_t j = i + 1; j < groups.size(); ++j) pairs.push_back({groups[i], groups[j]});
    }
    search(pairs);
  }
  return result;
}

}  // namespace stance::design
