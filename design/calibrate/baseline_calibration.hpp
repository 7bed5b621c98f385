#pragma once
// The fewest strength scales, as close to 1 as will do, that let the simulated subject stand
// at every posture on its baseline stimulation (issue 12 §4; the check is
// baseline_standing.hpp). What is known of the person is that they stood there (seed 001
// §2.6.1); what is not known is which of the model's muscle strengths (seed 000 Table I's
// population values, sim/muscle_table.cpp) is wrong for them. So the search changes one
// muscle group at a time (both sides and every electrode of it by one common scale), tries
// scales in order of their distance from 1 (1 +- step, 1 +- 2 step, ... within the model
// bounds), and keeps the group that passes closest to 1; only when no single group does, it
// tries pairs of groups. A feedback trial is never run.
#include <functional>
#include <string>
#include <vector>

#include "config/profile.hpp"
#include "design/calibrate/baseline_standing.hpp"

namespace stance::design {

struct CalibrationOptions {
  BaselineStandingOptions standing;
  double step = 0.05;
  double scale_min = 0.5;  // the model bounds of strength_scale (config/model_bounds.toml)
  double scale_max = 1.5;
  // Groups (seed 001 Table 2 abbreviations) to try; empty: every group the profile
  // stimulates at baseline in some posture (a muscle at 0 µs cannot matter).
  std::vector<std::string> groups;
  bool try_pairs = true;
  std::function<void(const std::string&)> progress;
};

struct CalibrationResult {
  bool needed = true;  // false: the profile already passes at scale 1
  bool found = false;
  std::vector<std::string> groups;  // the groups scaled
  double scale = 1.0;               // their common strength scale
  std::vector<PostureStanding> before;
  std::vector<PostureStanding> after;  // with the scale (when found)
  std::size_t evaluations = 0;      // whole-profile checks run
};

// The abbreviation of a muscle name "<side>_<abbrev>[_n]".
std::string group_of(const std::string& muscle_name);

// The profile with every muscle of `groups` at strength_scale `scale`.
config::Profile with_group_scale(const config::Profile& profile,
                                 const std::vector<std::string>& groups, double scale);

CalibrationResult calibrate_baseline(const config::Profile& profile,
                                     const std::vector<std::string>& postures,
                                     const CalibrationOptions& options);

}  // namespace stance::design
