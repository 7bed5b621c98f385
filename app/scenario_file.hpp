#pragma once
// Fault-injection scenario files (issue 4; every key is documented in docs/scenarios.md): a
// safety reviewer writes, in TOML and without code, a subject, timed operator commands and
// faults, and what the system must do. Validated like config: every problem in the file is
// collected and thrown as one config::ConfigError (file, key, value, rule).
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "app/control_loop.hpp"
#include "config/load.hpp"
#include "config/profile.hpp"
#include "core/time.hpp"
#include "safety/fault_action.hpp"
#include "safety/flags.hpp"
#include "sim/fault_injection/fault_spec.hpp"
#include "sim/subject.hpp"
#include "states/types.hpp"

namespace stance::app {

// One [[at]] entry: an operator command or a fault.
struct ScenarioEvent {
  Nanos t = 0;
  std::string key;  // "at[3]", for reports
  std::optional<states::Command> command;
  std::string command_text;  // as written
  std::optional<sim::faults::FaultSpec> fault;
};

// The invariants an `always` expectation checks at every tick.
enum class Invariant : std::uint8_t {
  pw_within_limits,       // every PW sent obeys design.md's interlock invariants
  subject_upright,        // the simulated subject never fell
  no_stimulation_in_sit,  // sit outside its ramps: nothing commanded, nothing delivered
  no_fault,               // the supervisor never entered `fault`
};
std::string_view to_string(Invariant i);
std::optional<Invariant> parse_invariant(std::string_view s);

struct Expectation {
  std::string key;  // "expect[2]"
  // within_s: some tick in [from, to] shows all of state, action, flag, reason, upright given.
  bool within = false;
  Nanos from = 0, to = 0;
  std::optional<states::State> state;
  std::optional<safety::FaultAction> action;
  std::optional<safety::FlagId> flag;  // raised at that tick
  std::optional<states::ReasonCode> reason;  // an event of that tick carries it (a refusal...)
  std::optional<bool> upright;  // the simulated subject is (true) or is not (false) up then
  // The simulated subject reports an engine fault (sim::Subject::engine_fault()) whose message
  // contains this text, e.g. "MuJoCo" (issue 13 "Bad input").
  std::optional<std::string> subject_fault;
  // always: the invariant holds at every tick of the run.
  Invariant invariant = Invariant::pw_within_limits;

  std::string describe() const;  // "within [12, 12.2] s: state fault, action hold_baseline"
};

struct Scenario {
  std::filesystem::path file;
  std::string description;
  std::string subject;  // profile name or path (a relative path is relative to the file)
  std::optional<std::filesystem::path> limits;
  std::uint64_t seed = 1;
  Nanos duration = 0;
  StimulationMode stimulation = StimulationMode::feedback;
  bool walker = true;
  // [scenario] model: the simulated subject (default two-plane); `stance scenario --model`
  // overrides it.
  sim::SubjectModel model = sim::SubjectModel::two_plane;
  std::vector<ScenarioEvent> events;  // in time order (file order among equal times)
  std::vector<Expectation> expectations;

  std::vector<sim::faults::FaultSpec> faults() const;
};

// Parses and validates `file`; throws config::ConfigError listing every problem.
Scenario load_scenario(const std::filesystem::path& file);

// Throws config::ConfigError naming each [[at]] subject_engine fault and each [[expect]]
// subject_fault when the scenario's model (after any --model override) is not 3d: only the 3-D
// subject has a physics engine to corrupt or to fault. load_scenario() checks the file's own
// model; run_scenario() checks the model it is asked to run.
void check_scenario_model(const Scenario& scenario);

// ReasonCode by its name ("refused_pre_stand_check", ...).
std::optional<states::ReasonCode> parse_reason_code(std::string_view s);

// The subject profile a scenario names, loaded and validated (config::ConfigError), then the
// scenario's profile-dependent keys checked against it: stimulator channels and postures.
config::Profile load_scenario_profile(const Scenario& scenario);

}  // namespace stance::app
