// Fault demands, their precedence and latching, warn, and the ways out through ack.
#include "bench.hpp"

namespace stance::states::testing {
namespace {

using safety::FaultDemand;

FaultDemand demand(FaultAction a, const char* why = "plate_left_stale: no sample for 30 ms") {
  return FaultDemand{a, why, true};
}

TEST_F(Supervisor, HoldBaselineFreezesFeedbackOnThePostureBaseline) {
  reach_lean_target();
  ASSERT_TRUE(to_setpoint(d, t).closed_loop);
  faults = demand(FaultAction::hold_baseline);
  const Update u = step();
  EXPECT_EQ(u.decision.state, State::fault);
  EXPECT_EQ(d.action, FaultAction::hold_baseline);
  EXPECT_TRUE(d.feedback_frozen);
  EXPECT_EQ(d.why.code, ReasonCode::fault_raised);
  EXPECT_EQ(d.why.text, "plate_left_stale: no sample for 30 ms");
  const control::Setpoint s = to_setpoint(d, t);
  EXPECT_FALSE(s.closed_loop);
  expect_baseline(s.baseline_us, kForward, 0.0);
  const Event* e = find_event(u.events, Event::Kind::fault_raised);
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->from, State::lean_target);
  EXPECT_EQ(e->to, State::fault);
}

TEST_F(Supervisor, HoldBaselineDuringAPostureRampGoesOnToThePostureBaseline) {
  reach_stand();
  step("lean forward");
  run_for(from_seconds(1.0));
  faults = demand(FaultAction::hold_baseline);
  step();
  ASSERT_EQ(d.state, State::fault);
  expect_baseline(to_setpoint(d, t).baseline_us, lerp(kErect, kForward, 0.505));  // no step
  run_for(from_seconds(1.0));
  expect_baseline(to_setpoint(d, t).baseline_us, kForward, 0.0);
}

TEST_F(Supervisor, HoldBaselineWhileSittingDownNeverStandsTheSubjectUp) {
  reach_stand();
  step("sit");
  run_for(from_seconds(1.0));
  faults = demand(FaultAction::hold_baseline);
  step();
  ASSERT_EQ(d.state, State::fault);
  run_for(cfg.stand_to_sit);
  expect_baseline(to_setpoint(d, t).baseline_us, kZero, 0.0);
  faults = {};
  in.stimulation_at_zero = true;
  EXPECT_EQ(step("ack").decision.state, State::sit);
}

TEST_F(Supervisor, ControlledSitRampsToZeroOverTheSitTime) {
  reach_stand();
  faults = demand(FaultAction::controlled_sit);
  step();
  const Nanos start = t;
  EXPECT_EQ(d.state, State::fault);
  EXPECT_EQ(d.action, FaultAction::controlled_sit);
  EXPECT_EQ(d.ramp_kind, RampKind::controlled_sit);
  run_for(cfg.stand_to_sit / 2);
  expect_baseline(to_setpoint(d, t).baseline_us, lerp(kErect, kZero, 0.5));
  run_for(cfg.stand_to_sit / 2);
  EXPECT_EQ(t, start + cfg.stand_to_sit);
  expect_baseline(to_setpoint(d, t).baseline_us, kZero, 0.0);
  EXPECT_EQ(d.state, State::fault) << "latched until ack";
}

TEST_F(Supervisor, ControlledSitKeepsARampDownAlreadyRunning) {
  reach_stand();
  step("sit");
  const Nanos sat = t;
  run_for(from_seconds(2.0));
  faults = demand(FaultAction::controlled_sit);
  step();
  EXPECT_EQ(d.state, State::fault);
  EXPECT_EQ(d.ramp_start, sat) << "restarting would only lengthen the ramp down";
  run_for(sat + cfg.stand_to_sit - t);
  EXPECT_FALSE(d.ramp);
  expect_baseline(to_setpoint(d, t).baseline_us, kZero, 0.0);
}

TEST_F(Supervisor, StimOffIsZeroAtOnce) {
  reach_stand();
  faults = demand(FaultAction::stim_off, "stimulator: output disagrees with command");
  step();
  EXPECT_EQ(d.state, State::fault);
  EXPECT_EQ(d.action, FaultAction::stim_off);
  EXPECT_FALSE(d.ramp);
  expect_baseline(to_setpoint(d, t).baseline_us, kZero, 0.0);
}

TEST_F(Supervisor, HigherDemandRaisesTheLatchedActionLowerNeverLowersIt) {
  reach_stand();
  faults = demand(FaultAction::hold_baseline);
  step();
  EXPECT_EQ(d.action, FaultAction::hold_baseline);
  step();
  EXPECT_TRUE(events.empty()) << "the same demand again changes nothing";

  faults = demand(FaultAction::controlled_sit, "joint sensor: NaN");
  const Update raised = step();
  EXPECT_EQ(d.action, FaultAction::controlled_sit);
  EXPECT_EQ(d.ramp_kind, RampKind::controlled_sit);
  const Event* e = find_event(raised.events, Event::Kind::fault_raised);
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->from, State::fault);
  EXPECT_EQ(e->why.text, "joint sensor: NaN");

  faults = demand(FaultAction::hold_baseline);
  run_for(from_ms(500));
  EXPECT_EQ(d.action, FaultAction::controlled_sit) << "a lower demand never lowers it";
  EXPECT_TRUE(d.ramp) << "and the ramp down goes on";

  faults = demand(FaultAction::stim_off);
  step();
  EXPECT_EQ(d.action, FaultAction::stim_off);
  expect_baseline(to_setpoint(d, t).baseline_us, kZero, 0.0);

  faults = demand(FaultAction::controlled_sit);
  step();
  EXPECT_EQ(d.action, FaultAction::stim_off);
  EXPECT_FALSE(d.ramp);
}

TEST_F(Supervisor, WarnNeverChangesTheStateAndIsReportedWhenItStarts) {
  reach_stand();
  faults = {FaultAction::warn, "interlock: r_gs clamped to p_max", false};
  Update u = step();
  EXPECT_EQ(u.decision.state, State::stand);
  EXPECT_EQ(d.action, FaultAction::warn);
  const Event* w = find_event(u.events, Event::Kind::warning);
  ASSERT_NE(w, nullptr);
  EXPECT_EQ(w->why.code, ReasonCode::warning);
  EXPECT_EQ(w->why.text, "interlock: r_gs clamped to p_max");

  const std::vector<Event> later = run_for(from_ms(500));
  EXPECT_EQ(find_event(later, Event::Kind::warning), nullptr) << "reported once per start";
  EXPECT_EQ(d.state, State::stand);
  EXPECT_TRUE(to_setpoint(d, t).closed_loop);

  faults = {};
  u = step();
  EXPECT_EQ(d.action, FaultAction::warn) << "cleared only once the cause has been gone a while";
  EXPECT_EQ(find_reason(u.events, ReasonCode::warning_cleared), nullptr);
  const std::vector<Event> gone = run_for(SupervisorDefaults::warning_clear_hold);
  EXPECT_EQ(d.action, FaultAction::none);
  EXPECT_NE(find_reason(gone, ReasonCode::warning_cleared), nullptr);
}

// A cause that comes and goes every other tick is one warning, cleared once, half a second
// after it last went: not a warning / cleared pair per tick.
TEST_F(Supervisor, AFlappingWarnCauseIsOneWarningNotOnePerTick) {
  reach_stand();
  std::vector<Event> all;
  for (int i = 0; i < 200; ++i) {
    faults = i % 2 == 0 ? FaultDemand{FaultAction::warn, "interlock: r_rf clamped (slew)", false}
                        : FaultDemand{};
    const Update u = step();
    all.insert(all.end(), u.events.begin(), u.events.end());
  }
  faults = {};
  const std::vector<Event> after = run_for(SupervisorDefaults::warning_clear_hold + from_ms(20));
  all.insert(all.end(), after.begin(), after.end());
  int warnings = 0, cleared = 0;
  for (const Event& e : all) {
    if (e.why.code == ReasonCode::warning) ++warnings;
    if (e.why.code == ReasonCode::warning_cleared) ++cleared;
  }
  EXPECT_EQ(warnings, 1);
  EXPECT_EQ(cleared, 1);
  EXPECT_EQ(d.state, State::stand);
  EXPECT_EQ(d.action, FaultAction::none);
}

TEST_F(Supervisor, HoldBaselineInSitLatchesWithoutStimulating) {
  faults = demand(FaultAction::hold_baseline);
  step();
  EXPECT_EQ(d.state, State::fault);
  expect_baseline(to_setpoint(d, t).baseline_us, kZero, 0.0);
}

TEST_F(Supervisor, FaultIsHandledBeforeTheCommandOfTheSameTick) {
  reach_stand();
  faults = demand(FaultAction::hold_baseline);
  const Update u = step("lean forward");
  EXPECT_EQ(u.decision.state, State::fault);
  const Event* r = find_event(u.events, Event::Kind::refused);
  ASSERT_NE(r, nullptr);
  EXPECT_EQ(r->why.code, ReasonCode::refused_ack_first);
}

TEST_F(Supervisor, AckAfterHoldBaselineStandsRampingFromTheHeldBaselineToErect) {
  reach_lean_target();
  faults = demand(FaultAction::hold_baseline);
  step();
  run_for(from_seconds(1.0));

  const Update refused = step("ack");
  ASSERT_NE(find_event(refused.events, Event::Kind::refused), nullptr);
  EXPECT_EQ(find_event(refused.events, Event::Kind::refused)->why.code,
            ReasonCode::refused_cause_present);
  EXPECT_NE(find_event(refused.events, Event::Kind::refused)->why.text.find("plate_left_stale"),
            std::string::npos);
  EXPECT_EQ(d.state, State::fault);

  faults = {};
  const Update u = step("ack");
  EXPECT_EQ(u.decision.state, State::stand);
  EXPECT_EQ(d.action, FaultAction::none);
  EXPECT_FALSE(d.feedback_frozen);
  EXPECT_EQ(d.posture, cfg.erect_index);
  EXPECT_EQ(d.ramp_kind, RampKind::posture_change);
  expect_baseline(d.baseline_from_us, kForward, 0.0);
  const Event* e = find_event(u.events, Event::Kind::fault_cleared);
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->why.code, ReasonCode::command_ack);
  EXPECT_EQ(e->command, "ack");
  EXPECT_TRUE(d.reset_integrators) << "closed loop restarts from fresh integrators";

  run_for(cfg.posture_change / 2);
  expect_baseline(to_setpoint(d, t).baseline_us, lerp(kForward, kErect, 0.5));
  run_for(cfg.posture_change / 2);
  expect_baseline(to_setpoint(d, t).baseline_us, kErect, 0.0);
}

TEST_F(Supervisor, AckAfterStimOffSitsOnceTheStimulatorReportsZero) {
  reach_stand();
  step("estop");
  ASSERT_EQ(d.action, FaultAction::stim_off);
  in.stimulation_at_zero = false;
  const Update early = step("ack");
  ASSERT_NE(find_event(early.events, Event::Kind::refused), nullptr);
  EXPECT_EQ(find_event(early.events, Event::Kind::refused)->why.code,
            ReasonCode::refused_cause_present);
  EXPECT_EQ(d.state, State::fault);

  in.stimulation_at_zero = true;
  EXPECT_EQ(step("ack").decision.state, State::sit);
  EXPECT_EQ(d.action, FaultAction::none);
}

TEST_F(Supervisor, AckDuringAControlledRampDownIsRefusedUntilItFinishes) {
  reach_stand();
  faults = demand(FaultAction::controlled_sit);
  step();
  faults = {};
  in.stimulation_at_zero = true;  // even if the stimulator said so, the ramp is not done
  run_for(from_seconds(1.0));
  const Update u = step("ack");
  ASSERT_NE(find_event(u.events, Event::Kind::refused), nullptr);
  EXPECT_NE(find_event(u.events, Event::Kind::refused)->why.text.find("ramping down"),
            std::string::npos);
  run_for(cfg.stand_to_sit);
  EXPECT_EQ(step("ack").decision.state, State::sit);
}

TEST_F(Supervisor, SitInFaultRampsDownAndLeadsToSitAfterAck) {
  reach_fault();  // hold_baseline on the erect baseline
  const Update u = step("sit");
  EXPECT_EQ(u.decision.state, State::fault);
  EXPECT_EQ(d.action, FaultAction::controlled_sit);
  EXPECT_TRUE(d.ramp);
  expect_baseline(d.baseline_from_us, kErect, 0.0);
  run_for(cfg.stand_to_sit);
  expect_baseline(to_setpoint(d, t).baseline_us, kZero, 0.0);
  in.stimulation_at_zero = true;
  EXPECT_EQ(step("ack").decision.state, State::sit);
}

TEST_F(Supervisor, EstopWinsOverEverythingInTheSameTick) {
  reach_stand();
  faults = demand(FaultAction::hold_baseline);
  in.actuator_busy = true;
  const Update u = step("estop");
  EXPECT_EQ(u.decision.state, State::fault);
  EXPECT_EQ(d.action, FaultAction::stim_off);
  EXPECT_EQ(d.why.code, ReasonCode::command_estop);
  EXPECT_EQ(u.events.size(), 1u);
}

}  // namespace
}  // namespace stance::states::testing
