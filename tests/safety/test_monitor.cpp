// The monitor composes the checks, the policy and the re-check as one tick runs them.
#include <cmath>
#include <functional>
#include <limits>
#include <vector>

#include "fixtures.hpp"
#include "safety/monitor.hpp"
#include "safety/profile_hash.hpp"

namespace stance::safety::testing {
namespace {

class MonitorTest : public ::testing::Test {
 protected:
  config::Profile profile = small_profile();
  SafetyMonitor monitor{profile, default_safety_config()};
  Interlock interlock{profile};
  Sensors s{profile};
  Nanos t = 0;
  std::vector<double> request{20.0, 40.0};

  // One tick: fresh sensors, input checks, then the interlock, re-check and write.
  CheckContext tick(CheckContext ctx, bool fresh = true) {
    t += kTick;
    ctx.now = t;
    if (fresh) s.sample(t, ctx.standing || !ctx.seated);
    monitor.check_inputs(s.view(), ctx);
    InterlockContext ic;
    ic.now = t;
    ic.zero_required = ctx.seated;
    ic.stim_off = monitor.demand().action == FaultAction::stim_off;
    SafeStimCommand out = interlock.apply(request, ic);
    OutputCheck o;
    o.now = t;
    o.requested_pw_us = request;
    o.command = &out;
    o.clamps = interlock.last_clamps();
    o.interlock = ic;
    if (!monitor.check_output(o)) out = interlock.off(t);
    monitor.note_written(out);
    s.apply(out);
    return ctx;
  }
  void run_for(Nanos d, const CheckContext& ctx) {
    const Nanos end = t + d;
    while (t < end) tick(ctx);
  }
};

TEST_F(MonitorTest, QuietStandingIsHealthy) {
  run_for(from_seconds(3.0), standing_at(0));
  EXPECT_FALSE(monitor.flags().any_raised()) << monitor.flags().active_list();
  EXPECT_EQ(monitor.demand().action, FaultAction::none);
}

TEST_F(MonitorTest, SeatedOnTaredPlatesStandIsAllowedFromTheFirstTick) {
  request = {0.0, 0.0};
  tick(seated_at(0));
  EXPECT_EQ(monitor.pre_stand_failure(), std::nullopt);
  s.plates.left.wrench.fz = -40.0;
  monitor.check_inputs(s.view(), seated_at(t));
  ASSERT_TRUE(monitor.pre_stand_failure().has_value());
  EXPECT_EQ(monitor.pre_stand_failure()->rfind("plate_not_zeroed", 0), 0u);
  monitor.check_inputs(s.view(), standing_at(t));
  EXPECT_EQ(monitor.pre_stand_failure(), std::nullopt) << "only while seated";
}

TEST_F(MonitorTest, EstopInputDemandsStimOffInTheSameTick) {
  run_for(from_ms(500), standing_at(0));
  CheckContext ctx = standing_at(0);
  ctx.estop_input = true;
  tick(ctx);
  EXPECT_EQ(monitor.demand().action, FaultAction::stim_off);
  EXPECT_EQ(monitor.demand().reason, "estop_input: e-stop input pressed");
  EXPECT_TRUE(monitor.demand().latching_cause_present);
}

TEST_F(MonitorTest, ProfileChangedAtRunTime) {
  CheckContext ctx = standing_at(0);
  ctx.profile_hash = profile_hash(profile);
  run_for(from_ms(100), ctx);
  EXPECT_FALSE(monitor.flags()[FlagId::profile_changed].raised);
  config::Profile edited = profile;
  edited.muscles[1].p_max_us = 200;
  ctx.profile_hash = profile_hash(edited);
  tick(ctx);
  EXPECT_EQ(monitor.demand().action, FaultAction::hold_baseline);
  EXPECT_EQ(monitor.demand().reason,
            "profile_changed: the profile in use differs from the one loaded at start");
}

// Each edit a reload or overwritten memory could make is seen, down to one byte of a name
// or the last bit of a number (the digest hashes 64-bit words: a name's tail shares a word).
TEST_F(MonitorTest, ProfileHashSeesEverySmallEdit) {
  const std::uint64_t base = profile_hash(profile);
  EXPECT_EQ(profile_hash(profile), base) << "a pure function of the profile";
  const std::vector<std::function<void(config::Profile&)>> edits = {
      [](config::Profile& p) { p.muscles[0].name.back() ^= 1; },
      [](config::Profile& p) { p.muscles[0].name += "x"; },
      [](config::Profile& p) { p.subject.name.push_back('\0'); },
      [](config::Profile& p) { p.muscles.back().p_norm_us += 1; },
      [](config::Profile& p) { p.gains_ml.ki = std::nextafter(p.gains_ml.ki, 1.0); },
      [](config::Profile& p) { p.limits.hardware_pw_max_us -= 1; },
      [](config::Profile& p) { p.postures.back().target_y_mm += 0.5; },
      [](config::Profile& p) { p.base_of_support_mm.pop_back(); },
  };
  for (std::size_t i = 0; i < edits.size(); ++i) {
    config::Profile edited = profile;
    edits[i](edited);
    EXPECT_NE(profile_hash(edited), base) << "edit " << i;
  }
}

TEST_F(MonitorTest, LoopOverrunAndWatchdog) {
  CheckContext ctx = standing_at(0);
  ctx.last_tick_duration = from_ms(9);
  tick(ctx);
  EXPECT_FALSE(monitor.flags()[FlagId::loop_overrun].raised);
  ctx.last_tick_duration = from_ms(14);
  tick(ctx);
  EXPECT_EQ(monitor.flags()[FlagId::loop_overrun].why, "control tick took 14 ms (limit 10.0 ms)");
  ctx.last_tick_duration = 0;
  ctx.watchdog_fired = true;
  ctx.watchdog_late_by = from_ms(104);
  tick(ctx);
  EXPECT_FALSE(monitor.flags()[FlagId::loop_overrun].raised);
  EXPECT_EQ(monitor.demand().reason,
            "watchdog_expired: control loop missed its deadline by 104 ms; the watchdog commanded "
            "hold_baseline");
  ctx.watchdog_fired = false;
  tick(ctx);
  EXPECT_EQ(monitor.demand().action, FaultAction::none) << "the supervisor keeps the latch, not us";
}

TEST_F(MonitorTest, StandingTimeWarnsThenSitsAfterTheGrace) {
  SafetyConfig c = default_safety_config();
  c.standing_grace = from_seconds(10.0);
  SafetyMonitor m(profile, c);  // the profile allows 60 s of standing
  Nanos now = 0;
  auto step = [&](bool standing) {
    now += kTick;
    s.sample(now, true);
    CheckContext ctx = standing_at(now);
    ctx.standing_stimulation = standing;
    m.check_inputs(s.view(), ctx);
  };
  // The clock starts at the first standing tick.
  for (int i = 0; i < 6000; ++i) step(true);
  EXPECT_FALSE(m.flags()[FlagId::standing_time_warning].raised);
  step(true);  // 60 s after the first standing tick
  EXPECT_EQ(m.demand().action, FaultAction::warn);
  EXPECT_EQ(m.demand().reason, "standing_time_warning: standing for 60 s, the limit is 60 s: sit within 10 s");
  for (int i = 0; i < 1000; ++i) step(true);  // 70 s
  EXPECT_EQ(m.demand().action, FaultAction::controlled_sit);
  EXPECT_FALSE(m.flags()[FlagId::stimulator_readback_mismatch].raised);
  step(false);  // seated again: the clock resets
  EXPECT_EQ(m.demand().action, FaultAction::none);
  step(true);
  EXPECT_FALSE(m.flags()[FlagId::standing_time_warning].raised);
}

TEST_F(MonitorTest, AClampedRequestIsAWarnNextTick) {
  run_for(from_ms(200), standing_at(0));
  request = {1000.0, 40.0};  // far above r_gs's p_max 36
  tick(standing_at(0));
  EXPECT_TRUE(monitor.flags()[FlagId::interlock_clamped].raised);
  tick(standing_at(0));
  EXPECT_EQ(monitor.demand().action, FaultAction::warn);
  EXPECT_EQ(monitor.demand().reason.rfind("interlock_clamped: interlock: r_gs requested 1000.0 us, sent", 0), 0u)
      << monitor.demand().reason;
}

TEST_F(MonitorTest, ANonFiniteRequestIsAControllerFault) {
  run_for(from_ms(200), standing_at(0));
  request = {std::numeric_limits<double>::quiet_NaN(), 40.0};
  tick(standing_at(0));
  tick(standing_at(0));
  EXPECT_EQ(monitor.demand().action, FaultAction::hold_baseline);
  EXPECT_EQ(monitor.demand().reason, "controller_fault: controller requested nan us for r_gs");
}

TEST_F(MonitorTest, ABrokenInvariantIsNeverWrittenAndDemandsStimOff) {
  // An interlock built from a looser profile stands in for an interlock with a bug.
  config::Profile loose = profile;
  loose.muscles[0].p_max_us = 100;
  Interlock buggy(loose);
  Nanos now = 0;
  bool refused = false;
  for (int i = 0; i < 20 && !refused; ++i) {
    now += kTick;
    InterlockContext ic;
    ic.now = now;
    const SafeStimCommand out = buggy.apply(std::vector<double>{80.0, 40.0}, ic);
    OutputCheck o;
    o.now = now;
    o.requested_pw_us = request;
    o.command = &out;
    o.interlock = ic;
    refused = !monitor.check_output(o);
    if (!refused) monitor.note_written(out);
  }
  ASSERT_TRUE(refused);
  EXPECT_EQ(monitor.last_violations().front().invariant, Invariant::pw_range);
  s.sample(now + kTick, true);
  monitor.check_inputs(s.view(), standing_at(now + kTick));
  EXPECT_EQ(monitor.demand().action, FaultAction::stim_off);
  EXPECT_EQ(monitor.demand().reason.rfind("invariant_violated: after the interlock, pw_range broken: r_gs: 50 us outside [0, 36] us", 0), 0u)
      << monitor.demand().reason;
}

TEST(MonitorConfig, AnInvalidConfigIsRefused) {
  SafetyConfig c = default_safety_config();
  c.watchdog_margin = 0;
  EXPECT_THROW(SafetyMonitor(small_profile(), c), std::invalid_argument);
}

}  // namespace
}  // namespace stance::safety::testing
