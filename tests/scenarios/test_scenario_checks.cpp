// The judge of a scenario run, fed hand-made observations: each invariant catches what it
// names, and each expectation reports its first passing or first violating instant.
#include <gtest/gtest.h>

#include "app/scenario_checks.hpp"
#include "config/load.hpp"
#include "safety/interlock.hpp"

namespace stance::app {
namespace {

const config::Profile& s1() {
  static const config::Profile p = config::load_profile_by_name("S1");
  return p;
}

// An interlock with wider limits than S1's, to make commands S1's limits must reject.
config::Profile permissive() {
  config::Profile p = s1();
  p.limits.hardware_pw_max_us = 1000;
  p.limits.slew_limit_us_per_s = 1e9;
  for (config::ElectrodeLimits& e : p.limits.electrode) e.charge_max_uc = 1e3;
  for (config::Muscle& m : p.muscles) m.p_max_us = 1000;
  return p;
}

// The file's first [[expect]], a within_s window [from, to]; the test says what it must show.
Expectation within_window(Nanos from, Nanos to) {
  Expectation x;
  x.key = "expect[1]";
  x.within = true;
  x.from = from;
  x.to = to;
  return x;
}

safety::SafeStimCommand command(safety::Interlock& interlock, Nanos t, double pw) {
  std::vector<double> request(s1().muscles.size(), pw);
  safety::InterlockContext ctx;
  ctx.now = t;
  return interlock.apply(request, ctx);
}

Observation at(Nanos t, const safety::SafeStimCommand* cmd, states::State state = states::State::stand) {
  Observation o;
  o.t = t;
  o.tick = static_cast<std::uint64_t>(t / from_ms(10));
  o.state = state;
  o.command = cmd;
  o.new_command = cmd != nullptr;
  o.delivered_pw_us.assign(s1().muscles.size(), 0);
  return o;
}

TEST(PwLimits, AcceptsWhatS1sInterlockEmits) {
  safety::Interlock interlock(s1());
  PwLimits limits(s1());
  for (int k = 1; k < 200; ++k) {
    const auto cmd = command(interlock, from_ms(10 * k), (k % 7) * 60.0 - 50.0);
    EXPECT_EQ(limits.check(at(from_ms(10 * k), &cmd)), "") << k;
  }
}

TEST(PwLimits, CatchesACeilingTheInterlockShouldHaveKept) {
  const config::Profile wide = permissive();
  safety::Interlock loose(wide);
  PwLimits limits(s1());
  const auto zero = command(loose, from_ms(10), 0.0);  // the interlock starts from off
  EXPECT_EQ(limits.check(at(from_ms(10), &zero)), "");
  const auto cmd = command(loose, from_ms(20), 600.0);
  const std::string v = limits.check(at(from_ms(20), &cmd));
  EXPECT_NE(v.find("> ceiling"), std::string::npos) << v;
  EXPECT_NE(v.find(s1().muscles[0].name), std::string::npos) << v;
}

TEST(PwLimits, CatchesASlewFasterThanTheLimit) {
  config::Profile fast = s1();
  fast.limits.slew_limit_us_per_s = 1e9;
  safety::Interlock loose(fast);
  PwLimits limits(s1());
  auto first = command(loose, from_ms(10), 0.0);
  EXPECT_EQ(limits.check(at(from_ms(10), &first)), "");
  // 5000 µs/s allows 50 µs in 10 ms; 200 µs in one tick is too fast.
  auto jump = command(loose, from_ms(20), 200.0);
  const std::string v = limits.check(at(from_ms(20), &jump));
  EXPECT_NE(v.find("slew limit"), std::string::npos) << v;
  // Under stim_off a drop to zero at once is the point, not a violation.
  auto off = command(loose, from_ms(30), 0.0);
  Observation o = at(from_ms(30), &off);
  o.action = safety::FaultAction::stim_off;
  EXPECT_EQ(limits.check(o), "");
}

TEST(PwLimits, CatchesStimulationUnderStimOffAndBelowTheClosedLoopFloor) {
  safety::Interlock interlock(s1());
  PwLimits limits(s1());
  // Ramp up within the slew limit to 100 µs on every channel.
  Nanos t = 0;
  for (int pw = 0; pw <= 100; pw += 25) {
    t += from_ms(10);
    auto c = command(interlock, t, pw);
    ASSERT_EQ(limits.check(at(t, &c)), "");
  }
  t += from_ms(10);
  auto held = command(interlock, t, 100.0);
  Observation o = at(t, &held);
  o.action = safety::FaultAction::stim_off;
  EXPECT_NE(limits.check(o).find("during stim_off"), std::string::npos);

  PwLimits fresh(s1());
  Observation floor = at(t, &held);
  floor.closed_loop = true;
  floor.baseline_us.assign(s1().muscles.size(), 100.0);
  EXPECT_EQ(fresh.check(floor), "");
  PwLimits fresh2(s1());
  floor.baseline_us.assign(s1().muscles.size(), 180.0);
  bool any_controlled = false;
  for (const auto& m : s1().muscles) any_controlled |= m.function == config::MuscleFunction::controlled;
  ASSERT_TRUE(any_controlled);
  // The first command has no predecessor, so it cannot be "rising at the slew limit".
  EXPECT_NE(fresh2.check(floor).find("closed-loop floor"), std::string::npos);
}

Scenario scenario_with(std::vector<Expectation> xs) {
  Scenario s;
  s.duration = from_seconds(10.0);
  s.expectations = std::move(xs);
  return s;
}

TEST(ExpectationJudge, WithinReportsTheFirstMatchingTick) {
  Expectation x = within_window(from_seconds(1.0), from_seconds(2.0));
  x.state = states::State::fault;
  x.action = safety::FaultAction::hold_baseline;
  const Scenario s = scenario_with({x});
  ExpectationJudge judge(s, s1());
  for (Nanos t = 0; t <= from_seconds(3.0); t += from_ms(10)) {
    Observation o = at(t, nullptr);
    if (t >= from_ms(1500)) {
      o.state = states::State::fault;
      o.action = t >= from_ms(1530) ? safety::FaultAction::hold_baseline : safety::FaultAction::warn;
    }
    judge.observe(o);
  }
  const auto r = judge.results();
  ASSERT_EQ(r.size(), 1u);
  EXPECT_TRUE(r[0].passed);
  ASSERT_TRUE(r[0].at);
  EXPECT_EQ(r[0].at->t, from_ms(1530));
}

TEST(ExpectationJudge, WithinFailsWhenTheWindowNeverShowsItAndSaysWhatItShowed) {
  Expectation x = within_window(from_seconds(1.0), from_seconds(2.0));
  x.state = states::State::fault;
  const Scenario s = scenario_with({x});
  ExpectationJudge judge(s, s1());
  for (Nanos t = 0; t <= from_seconds(3.0); t += from_ms(10)) {
    Observation o = at(t, nullptr);
    if (t >= from_ms(2010)) o.state = states::State::fault;  // too late
    judge.observe(o);
  }
  const auto r = judge.results();
  EXPECT_FALSE(r[0].passed);
  EXPECT_NE(r[0].detail.find("stand/none from 1.000 s"), std::string::npos) << r[0].detail;
}

TEST(ExpectationJudge, AlwaysKeepsTheFirstViolation) {
  Expectation upright;
  upright.key = "expect[1]";
  upright.invariant = Invariant::subject_upright;
  Expectation no_fault;
  no_fault.key = "expect[2]";
  no_fault.invariant = Invariant::no_fault;
  Expectation sit;
  sit.key = "expect[3]";
  sit.invariant = Invariant::no_stimulation_in_sit;
  const Scenario s = scenario_with({upright, no_fault, sit});
  ExpectationJudge judge(s, s1());
  for (Nanos t = 0; t <= from_seconds(3.0); t += from_ms(10)) {
    Observation o = at(t, nullptr, states::State::sit);
    if (t >= from_ms(2000)) {
      o.fallen = true;
      o.fall_reason = "ankle beyond 20 deg";
    }
    if (t == from_ms(500)) o.delivered_pw_us[2] = 40;  // in sit, outside a ramp
    judge.observe(o);
  }
  const auto r = judge.results();
  EXPECT_FALSE(r[0].passed);
  EXPECT_EQ(r[0].at->t, from_ms(2000));
  EXPECT_NE(r[0].detail.find("ankle"), std::string::npos);
  EXPECT_TRUE(r[1].passed);
  EXPECT_FALSE(r[2].passed);
  EXPECT_EQ(r[2].at->t, from_ms(500));
  EXPECT_NE(r[2].detail.find(s1().muscles[2].name), std::string::npos) << r[2].detail;
}

// subject_fault matches a tick whose subject reports an engine fault containing the text, and
// nothing else: no fault, or a fault with another message.
TEST(ExpectationJudge, SubjectFaultNeedsTheEngineMessageToContainTheText) {
  Expectation x = within_window(0, from_seconds(1.0));
  x.subject_fault = "weld drifted";
  Expectation y = within_window(0, from_seconds(1.0));
  y.subject_fault = "bad number in qvel";
  const Scenario s = scenario_with({x, y});
  ExpectationJudge judge(s, s1());
  for (Nanos t = 0; t <= from_seconds(1.0); t += from_ms(10)) {
    Observation o = at(t, nullptr);
    if (t >= from_ms(500)) o.subject_fault = "MuJoCo: bad number in qvel (...) at t = 0.500 s";
    judge.observe(o);
  }
  const auto r = judge.results();
  ASSERT_EQ(r.size(), 2u);
  EXPECT_FALSE(r[0].passed);
  EXPECT_NE(r[0].detail.find("(no subject fault) from 0.000 s"), std::string::npos) << r[0].detail;
  EXPECT_NE(r[0].detail.find("(subject fault \"MuJoCo: bad number in qvel"), std::string::npos)
      << r[0].detail;
  ASSERT_TRUE(r[1].passed);
  EXPECT_EQ(r[1].at->t, from_ms(500));
}

TEST(ExpectationJudge, FlagsAndReasonsMustBeSeenAtTheSameTick) {
  Expectation x = within_window(0, from_seconds(1.0));
  x.flag = safety::FlagId::walker_stale;
  x.reason = states::ReasonCode::fault_raised;
  const Scenario s = scenario_with({x});
  ExpectationJudge judge(s, s1());
  Observation a = at(from_ms(100), nullptr);
  a.flags = {safety::FlagId::walker_stale};
  judge.observe(a);
  EXPECT_FALSE(judge.results()[0].passed);
  Observation b = at(from_ms(110), nullptr);
  b.flags = {safety::FlagId::walker_stale};
  b.reasons = {states::ReasonCode::fault_raised};
  judge.observe(b);
  EXPECT_TRUE(judge.results()[0].passed);
  EXPECT_EQ(judge.results()[0].at->t, from_ms(110));
}

}  // namespace
}  // namespace stance::app
