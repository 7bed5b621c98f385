#pragma once
// What one tick is checked against in the randomised tests (design.md "Interlock invariants"
// and "Fault actions"), whichever rig produced it.
#include <gtest/gtest.h>

#include <algorithm>
#include <optional>
#include <string>
#include <vector>

#include "config/profile.hpp"
#include "safety/interlock.hpp"
#include "safety/invariants.hpp"
#include "states/types.hpp"

namespace stance::safety::testing {

struct TickObservation {
  states::Decision before;  // last tick's
  states::Decision after;   // this tick's
  std::optional<states::Command> command;
  FaultDemand demand;              // what the policy asked this tick
  InterlockContext interlock;      // the context the command was made for
  std::vector<double> baseline;    // interlock.baseline_us points here
  std::vector<InvariantViolation> oracle;  // an independent checker's verdict on `written`
  std::vector<ChannelCommand> written;     // what reached the stimulator
  bool output_ok = true;           // the loop's own re-check passed
};

struct Totals {
  long ticks = 0, faults_raised = 0, acks_cleared = 0, estops = 0;
  long states_seen[static_cast<int>(states::State::count)] = {};
};

inline void check_tick(const config::Profile& p, const TickObservation& r, Totals& totals,
                       std::uint64_t seed, int tick) {
  using states::State;
  const auto where = [&] {
    return "seed " + std::to_string(seed) + " tick " + std::to_string(tick) + " state " +
           std::string(states::to_string(r.after.state));
  };
  ASSERT_TRUE(r.output_ok) << where() << ": the real interlock broke an invariant";
  ASSERT_TRUE(r.oracle.empty()) << where() << ": " << r.oracle.front().detail;

  // Direct restatement of the invariants on what was written.
  ASSERT_EQ(r.written.size(), p.muscles.size());
  const bool zero = r.interlock.zero_required || r.interlock.stim_off;
  for (std::size_t i = 0; i < r.written.size(); ++i) {
    const config::Muscle& m = p.muscles[i];
    const int pw = r.written[i].pw_us;
    ASSERT_GE(pw, 0) << where();
    ASSERT_LE(pw, std::min(m.p_max_us, p.limits.hardware_pw_max_us)) << where();
    ASSERT_EQ(r.written[i].amplitude_ma, m.amplitude_ma) << where();
    ASSERT_LE(config::charge_per_phase_uc(m.amplitude_ma, pw),
              p.limits.of(m.electrode).charge_max_uc)
        << where();
    if (zero) {
      ASSERT_EQ(pw, 0) << where() << " " << m.name;
    }
  }
  if (r.after.state == State::sit && !r.after.ramp) {
    ASSERT_TRUE(r.interlock.zero_required) << where();
  }

  // Nothing clears itself: leaving fault takes an ack, with the cause gone.
  if (r.before.state == State::fault && r.after.state != State::fault) {
    ASSERT_TRUE(r.command && r.command->kind == states::Command::Kind::ack) << where();
    ASSERT_FALSE(r.demand.latching_cause_present) << where();
    ++totals.acks_cleared;
  }
  // In fault the latched action never goes down.
  if (r.before.state == State::fault && r.after.state == State::fault) {
    ASSERT_GE(r.after.action, r.before.action) << where();
  }
  // A latching demand is a fault this very tick, at least at the demanded action.
  if (latches(r.demand.action)) {
    ASSERT_EQ(r.after.state, State::fault) << where() << ": " << r.demand.reason;
    ASSERT_GE(r.after.action, r.demand.action) << where();
  }
  // E-stop, by command or input: stim_off in the same tick, from any state.
  const bool estop_cmd = r.command && r.command->kind == states::Command::Kind::estop;
  if (estop_cmd || r.demand.reason.rfind("estop_input", 0) == 0) {
    ASSERT_EQ(r.after.state, State::fault) << where();
    ASSERT_EQ(r.after.action, FaultAction::stim_off) << where();
    for (const ChannelCommand& c : r.written) ASSERT_EQ(c.pw_us, 0) << where();
    ++totals.estops;
  }
  if (r.after.state == State::fault && r.before.state != State::fault) ++totals.faults_raised;
  ++totals.states_seen[static_cast<int>(r.after.state)];
  ++totals.ticks;
}

// The generator must reach every state and both ways out of fault, or it tests little.
inline void expect_coverage(const Totals& totals, int sequences, const char* rig) {
  std::printf("%s: %d sequences, %ld ticks: %ld faults raised, %ld cleared by ack, %ld e-stop ticks\n",
              rig, sequences, totals.ticks, totals.faults_raised, totals.acks_cleared, totals.estops);
  for (int s = 0; s < static_cast<int>(states::State::count); ++s) {
    const auto state = static_cast<states::State>(s);
    std::printf("  %-12s %ld ticks\n", std::string(states::to_string(state)).c_str(),
                totals.states_seen[s]);
    EXPECT_GT(totals.states_seen[s], 0) << states::to_string(state);
  }
  EXPECT_GT(totals.acks_cleared, sequences / 20);
  EXPECT_GT(totals.estops, sequences / 20);
}

}  // namespace stance::safety::testing
