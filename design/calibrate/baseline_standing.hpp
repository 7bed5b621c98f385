#pragma once
// Does the simulated subject stand at a posture on its baseline stimulation alone? The
// baseline-only check behind `stance-design calibrate-baseline` (issue 12 §4): seed 001
// (001_33ff92f7b248e535.txt) §2.6.1 says both subjects stood in all four postures with their
// baseline stimulation and held the targets "with the help of the display and their arms".
// That sentence is data about the person's body, so a model that falls there, or cannot hold
// the target, has a body that is wrong. No feedback runs here, and no outcome of a feedback
// trial is looked at: calibrating on those would tune the subject to the result.
//
// One check = stand up (the supervisor's sit-to-stand ramp), lean to the posture, then quiet
// standing with the open-loop baseline, no pull. It passes when the subject did not fall, the
// supervisor never faulted, the mean CoP over the last `judge_s` is within the posture's
// tolerance of its target, and the steady walker force over that window is at most
// `max_walker_fraction_bw` of body weight (the bound the profiles' targets were set with:
// config/subjects/*.toml, "at most 15 % BW on the walker").
#include <cstdint>
#include <string>
#include <vector>

#include "config/profile.hpp"
#include "sim/subject.hpp"

namespace stance::design {

struct BaselineStandingOptions {
  double quiet_s = 10.0;  // quiet standing after the posture is reached
  double judge_s = 3.0;   // the window at its end that is judged
  double max_walker_fraction_bw = 0.15;
  double timeout_s = 20.0;  // for each ramp to finish
  std::vector<std::uint64_t> seeds{101, 102};  // the subject's noise; one run each
  sim::SubjectModel model = sim::SubjectModel::two_plane;  // the simulated subject (--model)
};

struct PostureStanding {
  std::string posture;
  std::uint64_t seed = 0;
  bool fell = false;
  bool faulted = false;
  bool reached = false;  // the ramps finished in time
  double cop_error_mm = 0.0;  // |mean CoP - target| over the judged window
  double walker_fraction_bw = 0.0;  // mean walker force magnitude / body weight, same window
  bool passed = false;
  std::string why;  // empty when passed
};

// One run per posture of `postures` (all of the profile's when empty) and seed.
std::vector<PostureStanding> check_baseline_standing(const config::Profile& profile,
                                                     const std::vector<std::string>& postures,
                                                     const BaselineStandingOptions& options);

bool all_passed(const std::vector<PostureStanding>& results);

}  // namespace stance::design
