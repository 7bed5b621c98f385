#pragma once
// A supervisor stepped in virtual time, as the paced loop would step it (100 Hz), with the
// helpers that walk it into each state of design.md's matrix.
#include <gtest/gtest.h>

#include <optional>
#include <string>
#include <vector>

#include "config/profile.hpp"
#include "states/supervisor.hpp"

namespace stance::states::testing {

constexpr Nanos kTick = from_ms(10);

// Three muscles, three postures: enough to see erect vs lean baselines and moving targets.
inline config::Profile test_profile() {
  config::Profile p;
  p.subject.name = "T1";
  p.subject.mass_kg = 60.0;  // 588.6 N
  p.pulls = {3.0, 2.0, 3.0, 0.0};  // FO, BA, RI, LE (% BW); LE left out on purpose
  auto muscle = [](std::string name, int p_norm, std::optional<int> lean) {
    config::Muscle m;
    m.name = std::move(name);
    m.p_norm_us = p_norm;
    m.p_max_us = 250;
    m.lean_p_norm_us = lean;
    return m;
  };
  p.muscles = {muscle("r_gs", 100, 120), muscle("l_gs", 80, std::nullopt),
               muscle("r_vl", 200, 180)};
  p.postures = {{"erect", 0.0, 0.0, 10.0}, {"forward", 40.0, 0.0, 10.0},
                {"forward-right", 30.0, -20.0, 12.0}};
  return p;
}

inline const std::vector<double> kErect{100.0, 80.0, 200.0};
inline const std::vector<double> kForward{120.0, 80.0, 180.0};  // lean_p_norm where given
inline const std::vector<double> kZero{0.0, 0.0, 0.0};

inline Command parse(const std::string& text) {
  const ParsedCommand p = parse_command(text);
  EXPECT_TRUE(p.command.has_value()) << text << ": " << p.error;
  return p.command.value_or(Command{});
}

inline void expect_baseline(const std::vector<double>& got, const std::vector<double>& want,
                            double tol = 1e-9) {
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t i = 0; i < got.size(); ++i) EXPECT_NEAR(got[i], want[i], tol) << "muscle " << i;
}

inline std::vector<double> lerp(const std::vector<double>& a, const std::vector<double>& b,
                                double alpha) {
  std::vector<double> out(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) out[i] = a[i] + alpha * (b[i] - a[i]);
  return out;
}

// Field by field: "a refused command changes nothing" means exactly this.
inline void expect_same_decision(const Decision& a, const Decision& b) {
  EXPECT_EQ(a.state, b.state);
  EXPECT_EQ(a.action, b.action);
  EXPECT_EQ(a.why.code, b.why.code);
  EXPECT_EQ(a.why.text, b.why.text);
  EXPECT_EQ(a.since, b.since);
  EXPECT_EQ(a.ramp, b.ramp);
  EXPECT_EQ(a.ramp_kind, b.ramp_kind);
  EXPECT_EQ(a.ramp_start, b.ramp_start);
  EXPECT_EQ(a.ramp_duration, b.ramp_duration);
  EXPECT_EQ(a.baseline_from_us, b.baseline_from_us);
  EXPECT_EQ(a.baseline_to_us, b.baseline_to_us);
  EXPECT_EQ(a.target_from_mm.x, b.target_from_mm.x);
  EXPECT_EQ(a.target_from_mm.y, b.target_from_mm.y);
  EXPECT_EQ(a.target_to_mm.x, b.target_to_mm.x);
  EXPECT_EQ(a.target_to_mm.y, b.target_to_mm.y);
  EXPECT_EQ(a.posture, b.posture);
  EXPECT_EQ(a.feedback_on, b.feedback_on);
  EXPECT_EQ(a.feedback_frozen, b.feedback_frozen);
  EXPECT_EQ(a.resume_state, b.resume_state);
  EXPECT_EQ(a.disturbance_since, b.disturbance_since);
  EXPECT_EQ(a.peak_cop_error_mm, b.peak_cop_error_mm);
  EXPECT_EQ(a.cop_over_since, b.cop_over_since);
  EXPECT_EQ(a.walker_over_since, b.walker_over_since);
  EXPECT_EQ(a.quiet_since, b.quiet_since);
  EXPECT_EQ(a.fire_pull.has_value(), b.fire_pull.has_value());
  EXPECT_EQ(a.closed_loop, b.closed_loop);
  EXPECT_EQ(a.reset_integrators, b.reset_integrators);
  EXPECT_EQ(a.controller, b.controller);
  EXPECT_EQ(a.controller_since, b.controller_since);
}

inline const Event* find_event(const std::vector<Event>& events, Event::Kind kind) {
  for (const Event& e : events) {
    if (e.kind == kind) return &e;
  }
  return nullptr;
}

inline const Event* find_reason(const std::vector<Event>& events, ReasonCode code) {
  for (const Event& e : events) {
    if (e.why.code == code) return &e;
  }
  return nullptr;
}

class Supervisor : public ::testing::Test {
 protected:
  SupervisorConfig cfg = make_supervisor_config(test_profile());
  Decision d = initial_decision(cfg, /*feedback_on=*/true);
  SupervisorInputs in = quiet();
  safety::FaultDemand faults;
  Nanos t = 0;
  std::vector<Event> events;  // of the last step
  // The subject holds the displayed target unless a test moves the CoP itself.
  bool subject_on_target = true;

  SupervisorInputs quiet() const {
    SupervisorInputs q;
    q.cop_valid = true;
    q.cop_mm = cfg.posture_target_mm[cfg.erect_index];
    return q;
  }

  // One tick: t += 10 ms, update, keep the result.
  Update step(const std::optional<Command>& cmd = std::nullopt) {
    t += kTick;
    if (subject_on_target) in.cop_mm = d.target_at(t);
    Update u = update(t, d, in, faults, cmd, cfg);
    d = u.decision;
    events = u.events;
    return u;
  }
  Update step(const std::string& text) { return step(std::optional<Command>(parse(text))); }

  // Steps until at least `duration` has passed; returns every event on the way.
  std::vector<Event> run_for(Nanos duration) {
    std::vector<Event> all;
    const Nanos end = t + duration;
    while (t < end) {
      step();
      all.insert(all.end(), events.begin(), events.end());
    }
    return all;
  }

  void reach_stand() {
    ASSERT_EQ(step("stand").decision.state, State::stand);
    run_for(cfg.sit_to_stand);
    ASSERT_EQ(d.state, State::stand);
    ASSERT_FALSE(d.ramp);
  }
  void reach_lean_target() {
    reach_stand();
    ASSERT_EQ(step("lean forward").decision.state, State::lean_target);
    run_for(cfg.posture_change);
    ASSERT_EQ(d.state, State::lean_target);
    ASSERT_FALSE(d.ramp);
  }
  // The actuator keeps announcing its pull, so the state stays perturbed.
  void reach_perturbed() {
    reach_stand();
    in.actuator_busy = true;
    ASSERT_EQ(step().decision.state, State::perturbed);
  }
  // The CoP keeps moving, so recovery does not settle on the next tick.
  void reach_recovery() {
    reach_perturbed();
    in.actuator_busy = false;
    in.cop_speed_mm_s = 10.0 * cfg.settle_speed_mm_s;
    ASSERT_EQ(step().decision.state, State::recovery);
  }
  // hold_baseline from standing; the cause has cleared since, so ack is possible.
  void reach_fault() {
    reach_stand();
    faults = {safety::FaultAction::hold_baseline, "plate_left_stale: no sample for 30 ms", true};
    ASSERT_EQ(step().decision.state, State::fault);
    faults = {};
    ASSERT_EQ(step().decision.state, State::fault);
  }
  void reach(State s) {
    switch (s) {
      case State::sit: step(); break;
      case State::stand: reach_stand(); break;
      case State::lean_target: reach_lean_target(); break;
      case State::perturbed: reach_perturbed(); break;
      case State::recovery: reach_recovery(); break;
      case State::fault: reach_fault(); break;
      case State::count: FAIL() << "no such state";
    }
  }
};

}  // namespace stance::states::testing
