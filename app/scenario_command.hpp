#pragma once
// `stance scenario FILE...`: runs each fault-injection scenario and prints PASS or FAIL per
// expectation with its first passing or violating tick. Exit status: 0 when every expectation
// of every file passed, 1 when any failed, 2 when a file (or the profile it names) is invalid
// (every file is still tried, so one bad file does not hide the others' results).
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "sim/subject.hpp"

namespace stance::app {

struct ScenarioCommandOptions {
  std::vector<std::string> files;
  bool quiet = false;  // no event list, only the PASS/FAIL lines and the verdicts
  std::optional<std::string> record_file;  // CSV of every control tick; one file only
  std::string command_line;  // as typed, for the recording's sidecar
  // --model: overrides every file's [scenario] model when given.
  std::optional<sim::SubjectModel> model;
};

int run_scenario_command(const ScenarioCommandOptions& options, std::FILE* out = stdout,
                         std::FILE* err = stderr);

}  // namespace stance::app
