#include "control/muscle_allocation.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <utility>

namespace stance::control {

namespace {

std::invalid_argument problem(const std::string& muscle, const std::string& rule) {
  return std::invalid_argument("MuscleAllocation: muscle '" + muscle + "': " + rule);
}

struct ParsedName {
  bool right;
  std::string abbrev;
};

// <r|l>_<abbrev>[_<n>] (design.md "Frames, units, names").
ParsedName parse(const std::string& name) {
  const auto bad = [&] { return problem(name, "name is not <r|l>_<abbrev>[_<n>]"); };
  if (name.size() < 4 || (name[0] != 'r' && name[0] != 'l') || name[1] != '_') throw bad();
  const std::size_t end = name.find('_', 2);
  std::string abbrev = name.substr(2, end == std::string::npos ? std::string::npos : end - 2);
  if (end != std::string::npos) {
    const std::string index = name.substr(end + 1);
    if (index.empty() ||
        !std::all_of(index.begin(), index.end(), [](char c) { return c >= '0' && c <= '9'; })) {
      throw bad();
    }
  }
  return {name[0] == 'r', abbrev};
}

double electrode_share(const MuscleGroup& g, config::Electrode e) {
  switch (e) {
    case config::Electrode::nerve_cuff:
      return g.electrode_share.nerve_cuff;
    case config::Electrode::surface:
      return g.electrode_share.surface;
    case config::Electrode::intramuscular:
    case config::Electrode::epimysial:
      return g.electrode_share.implanted;
  }
  return 1.0;
}

double recruitment(const MuscleStrength& m, double pw_us) {
  return std::clamp((pw_us - m.threshold_us) / (m.saturation_us - m.threshold_us), 0.0, 1.0);
}

}  // namespace

std::optional<Joint> joint_of(MuscleDof dof, bool right) {
  switch (dof) {
    case MuscleDof::ankle_pf:
      return right ? Joint::r_ankle_pf : Joint::l_ankle_pf;
    case MuscleDof::knee_ext:
      return right ? Joint::r_knee_fe : Joint::l_knee_fe;
    case MuscleDof::hip_ext:
      return right ? Joint::r_hip_fe : Joint::l_hip_fe;
    case MuscleDof::trunk_ext:
      return Joint::trunk_pitch;  // both sides' extensors, one DOF
    case MuscleDof::hip_abd:
      return right ? Joint::r_hip_ab : Joint::l_hip_ab;
    case MuscleDof::trunk_lateral:
    case MuscleDof::count:
      break;
  }
  return std::nullopt;
}

MuscleAllocation::MuscleAllocation(const std::vector<config::Muscle>& muscles,
                                   const std::vector<double>& floor_us) {
  if (!floor_us.empty() && floor_us.size() != muscles.size()) {
    throw std::invalid_argument("MuscleAllocation: " + std::to_string(floor_us.size()) +
                                " floors for " + std::to_string(muscles.size()) + " muscles");
  }
  std::map<std::pair<bool, std::string>, int> electrodes;
  std::vector<std::pair<bool, std::string>> keys;
  for (std::size_t i = 0; i < muscles.size(); ++i) {
    const config::Muscle& c = muscles[i];
    const ParsedName parsed = parse(c.name);
    const MuscleGroup* group = find_muscle_group(parsed.abbrev);
    if (group == nullptr) {
      throw problem(c.name, "'" + parsed.abbrev +
                                "' is not one of seed 001 Table 2's "
                                "abbreviations (gs ta va vl am gx sm le te rf gm ab ip tf sa ql)");
    }
    MuscleStrength m;
    m.name = c.name;
    m.threshold_us = c.threshold_us;
    m.saturation_us = c.saturation_us;
    m.p_max_us = c.p_max_us;
    m.floor_us = floor_us.empty() ? static_cast<double>(c.p_norm_us) : floor_us[i];
    if (!(m.threshold_us >= 0.0) || !(m.saturation_us > m.threshold_us)) {
      throw problem(c.name, "needs 0 <= threshold_us (" + std::to_string(c.threshold_us) +
                                ") < saturation_us (" + std::to_string(c.saturation_us) + ")");
    }
    if (!std::isfinite(m.floor_us) || m.floor_us < 0.0 || m.floor_us > m.p_max_us) {
      throw problem(c.name, "floor " + std::to_string(m.floor_us) +
                                " us is outside [0, p_max_us = " + std::to_string(c.p_max_us) +
                                "]");
    }
    const double share = electrode_share(*group, c.electrode) * c.strength_scale;
    double largest = 0.0;
    for (std::size_t a = 0; a < group->action_count; ++a) {
      const MuscleAction& act = group->actions[a];
      const std::optional<Joint> j = joint_of(act.dof, parsed.right);
      if (!j) continue;
      m.moment_per_excitation_nm[joint_index(*j)] += act.max_moment_nm * share;
      if (std::abs(act.max_moment_nm) > largest) {
        largest = std::abs(act.max_moment_nm);
        m.primary = *j;
      }
    }
    m.floor_excitation = recruitment(m, m.floor_us);
    m.max_excitation = recruitment(m, m.p_max_us);
    keys.emplace_back(parsed.right, parsed.abbrev);
    ++electrodes[keys.back()];
    muscles_.push_back(std::move(m));
  }
  // Two electrodes on one muscle and side (S2's l_gx_1, l_gx_2) share its moments.
  for (std::size_t i = 0; i < muscles_.size(); ++i) {
    for (double& s : muscles_[i].moment_per_excitation_nm) s /= electrodes[keys[i]];
  }
  out_.excitation.assign(muscles_.size(), 0.0);
  out_.pw_us.assign(muscles_.size(), 0.0);
}

double MuscleAllocation::pw_of(std::size_t i, double excitation) const {
  const MuscleStrength& m = muscles_[i];
  if (!(excitation > 0.0)) return m.floor_us;
  const double pw = m.threshold_us + std::min(excitation, 1.0) * (m.saturation_us - m.threshold_us);
  return std::clamp(pw, m.floor_us, m.p_max_us);
}

double MuscleAllocation::capacity_nm(Joint d, bool positive) const {
  double sum = 0.0;
  for (const MuscleStrength& m : muscles_) {
    const double s = m.moment_per_excitation_nm[joint_index(d)];
    if (m.primary == d && (positive ? s > 0.0 : s < 0.0)) sum += m.max_excitation * s;
  }
  return sum;
}

const Allocation& MuscleAllocation::allocate(const JointVector& desired_nm,
                                             const JointMask& active) {
  const std::size_t n = muscles_.size();
  for (std::size_t i = 0; i < n; ++i) out_.excitation[i] = muscles_[i].floor_excitation;

  for (const Joint d : kAllocationOrder) {
    const std::size_t k = joint_index(d);
    if (!active[k] || !std::isfinite(desired_nm[k])) continue;
    double others = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      if (muscles_[i].primary != d)
        others += out_.excitation[i] * muscles_[i].moment_per_excitation_nm[k];
    }
    const double need = desired_nm[k] - others;
    const bool positive = need >= 0.0;
    double antagonist_floor = 0.0, agonist_strength = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      if (muscles_[i].primary != d) continue;
      const double s = muscles_[i].moment_per_excitation_nm[k];
      if ((s > 0.0) == positive) {
        agonist_strength += s;
      } else {
        antagonist_floor += muscles_[i].floor_excitation * s;
      }
    }
    if (agonist_strength == 0.0) continue;  // nothing on this DOF pulls that way
    const double u = (need - antagonist_floor) / agonist_strength;
    for (std::size_t i = 0; i < n; ++i) {
      const MuscleStrength& m = muscles_[i];
      if (m.primary != d || (m.moment_per_excitation_nm[k] > 0.0) != positive) continue;
      out_.excitation[i] = std::clamp(u, m.floor_excitation, m.max_excitation);
    }
  }

  out_.achieved_nm.fill(0.0);
  for (std::size_t i = 0; i < n; ++i) {
    out_.pw_us[i] = pw_of(i, out_.excitation[i]);
    for (std::size_t k = 0; k < kJointCount; ++k) {
      out_.achieved_nm[k] += out_.excitation[i] * muscles_[i].moment_per_excitation_nm[k];
    }
  }
  return out_;
}

}  // namespace stance::control
