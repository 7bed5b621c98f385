#pragma once
// Runs one fault-injection scenario against the simulated subject, tick by tick in virtual
// time: operator commands and faults at their times, every instant observed and judged.
// A control_loop stall is played by letting ticks pass without running the loop (the world
// keeps moving, the stimulator keeps its last command); the watchdog is polled in virtual time
// meanwhile, as its own thread would poll it.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "app/scenario_checks.hpp"
#include "app/scenario_file.hpp"
#include "states/types.hpp"

namespace stance::app {

struct ScenarioRunOptions {
  std::optional<std::filesystem::path> record_file;  // CSV of every control tick (--record)
  std::string command_line;  // for the recording's sidecar
};

struct ScenarioRun {
  std::vector<ExpectationResult> results;  // in the file's order
  std::uint64_t ticks_run = 0;
  std::uint64_t ticks_stalled = 0;
  bool fell = false;
  Nanos fell_at = 0;
  std::string fall_reason;
  std::string engine_fault;  // the subject's engine fault message, empty if it had none
  std::vector<states::Event> events;  // every supervisor event of the run, in order
  std::vector<std::string> notes;     // what the runner itself did (watchdog, late commands)
  bool passed() const;
};

// Throws config::ConfigError (nothing run) when the scenario asks what its model cannot do
// (check_scenario_model).
ScenarioRun run_scenario(const Scenario& scenario, const config::Profile& profile,
                         const ScenarioRunOptions& options = {});

// The report `stance scenario` prints: a header, the events (unless `events` is false), one
// PASS/FAIL line per expectation with its first passing or violating tick, and a verdict.
std::string format_report(const Scenario& scenario, const ScenarioRun& run, bool events = true);

}  // namespace stance::app
