#pragma once
// Judging a scenario run: what was observed at each instant, the invariants of design.md
// checked independently of the interlock that is meant to enforce them, and the within_s
// windows. Each expectation keeps its first passing or first violating instant for the report.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "app/scenario_file.hpp"
#include "config/profile.hpp"
#include "safety/safe_stim_command.hpp"

namespace stance::app {

// One instant of the run: a control tick, or a stalled tick where the loop did not run (the
// state is then the last one decided; the action is what the watchdog commanded, if it did).
struct Observation {
  Nanos t = 0;
  std::uint64_t tick = 0;  // index of the instant in the run
  bool loop_ran = true;
  states::State state = states::State::sit;
  bool ramp = false;
  safety::FaultAction action = safety::FaultAction::none;
  bool closed_loop = false;
  std::vector<double> baseline_us;  // per muscle, as the interlock was given it this tick
  // Which closed-loop floor applies (safety/interlock.hpp): the controller the request
  // followed, or a blend between two.
  safety::FloorMode floor_mode = safety::FloorMode::cop;
  std::vector<safety::FlagId> flags;  // raised this tick
  std::vector<states::ReasonCode> reasons;  // of the supervisor's events this tick
  // What the stimulator was told, and whether it was told at this instant.
  const safety::SafeStimCommand* command = nullptr;
  bool new_command = false;
  std::vector<int> delivered_pw_us;  // per muscle, what the simulated muscles receive
  bool fallen = false;
  std::string fall_reason;
  std::string subject_fault;  // the subject's engine fault message; empty while it has none
  std::string why;  // reason of the last state change, for reports
};

struct ExpectationResult {
  const Expectation* expectation = nullptr;
  bool passed = false;
  std::optional<Observation> at;  // first match (within) or first violation (always)
  std::string detail;            // what was wrong, or what was seen instead
};

// The interlock invariants (design.md) re-derived from the profile, checked on every command.
class PwLimits {
 public:
  explicit PwLimits(const config::Profile& profile);
  // Empty when `obs`'s new command satisfies every invariant, else the first broken one.
  std::string check(const Observation& obs);

 private:
  struct Channel {
    std::string muscle;
    int channel = 0;
    int ceiling_us = 0;
    double amplitude_ma = 0.0;
    double charge_max_uc = 0.0;
    bool controlled = false;
    int joint_floor_us = 0;  // joint_min_us, default p_norm (issue 14)
  };
  std::vector<Channel> channels_;
  double slew_us_per_s_ = 0.0;
  std::vector<int> last_pw_;
  Nanos last_t_ = 0;
  bool have_last_ = false;
};

class ExpectationJudge {
 public:
  ExpectationJudge(const Scenario& scenario, const config::Profile& profile);
  void observe(const Observation& obs);
  std::vector<ExpectationResult> results() const;

 private:
  struct Tracker {
    const Expectation* x = nullptr;
    std::optional<Observation> first;  // match or violation
    std::string detail;
    // within_s: what the window showed instead, as runs of "state/action"
    std::vector<std::pair<Nanos, std::string>> seen;
  };
  std::string violation(const Expectation& x, const Observation& obs);
  static bool matches(const Expectation& x, const Observation& obs);

  std::vector<Tracker> trackers_;
  std::vector<std::string> muscles_;  // profile order
  PwLimits pw_;
  std::string pw_violation_;  // this instant's, computed once for every pw_within_limits
};

}  // namespace stance::app
