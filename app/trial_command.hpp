#pragma once
// `stance trial`: the seed 001 protocol against the simulated subject, with the Table 4
// shaped report.
#include <cstdint>
#include <string>
#include <vector>

#include "sim/subject.hpp"

namespace stance::app {

struct TrialCommandOptions {
  std::string subject = "S1";
  std::string limits_file;
  std::uint64_t seed = 1;
  double gain_scale = 1.0;
  sim::SubjectModel model = sim::SubjectModel::two_plane;  // --model: every trial's subject
  std::vector<std::string> postures{"erect", "forward", "forward-right", "forward-left"};
  std::size_t trials = 3;  // per posture and condition (seed 001 §2.7: 3 + 3)
  std::string csv_file;
  std::string json_file;
  bool quiet = false;
};

int run_trial_command(const TrialCommandOptions& options);

}  // namespace stance::app
