#include "app/scenario_command.hpp"

#include <exception>

#include <fmt/format.h>

#include "app/scenario_file.hpp"
#include "app/scenario_runner.hpp"
#include "config/load.hpp"

namespace stance::app {

int run_scenario_command(const ScenarioCommandOptions& options, std::FILE* out, std::FILE* err) {
  if (options.files.empty()) {
    std::fprintf(err, "error: no scenario file given\n");
    return 2;
  }
  if (options.record_file && options.files.size() != 1) {
    std::fprintf(err, "error: --record takes one scenario file, got %zu\n", options.files.size());
    return 2;
  }
  bool any_failed = false;
  bool any_invalid = false;
  std::size_t passed = 0;
  for (const std::string& file : options.files) {
    try {
      Scenario scenario = load_scenario(file);
      if (options.model) scenario.model = *options.model;
      const config::Profile profile = load_scenario_profile(scenario);
      ScenarioRunOptions run_options;
      if (options.record_file) run_options.record_file = *options.record_file;
      run_options.command_line = options.command_line;
      const ScenarioRun run = run_scenario(scenario, profile, run_options);
      std::fputs(format_report(scenario, run, !options.quiet).c_str(), out);
      if (run.passed()) {
        ++passed;
      } else {
        any_failed = true;
      }
    } catch (const config::ConfigError& e) {
      std::fprintf(err, "scenario %s rejected; nothing was run:\n%s\n", file.c_str(), e.what());
      any_invalid = true;
    } catch (const std::exception& e) {
      std::fprintf(err, "scenario %s: error: %s\n", file.c_str(), e.what());
      any_invalid = true;
    }
    std::fflush(out);
  }
  if (options.files.size() > 1) {
    std::fprintf(out, "%zu of %zu scenarios passed\n", passed, options.files.size());
  }
  if (any_invalid) return 2;
  return any_failed ? 1 : 0;
}

}  // namespace stance::app
