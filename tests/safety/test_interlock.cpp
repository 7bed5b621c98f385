#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "safety/interlock.hpp"
#include "safety/invariants.hpp"

namespace stance::safety {
namespace {

config::Profile two_muscle_profile() {
  config::Profile p;
  p.limits.hardware_pw_max_us = 250;
  p.limits.slew_limit_us_per_s = 2500.0;  // 25 µs per 10 ms tick
  p.limits.electrode[static_cast<int>(config::Electrode::intramuscular)] = {20.0, 5.0};
  p.limits.electrode[static_cast<int>(config::Electrode::surface)] = {100.0, 10.0};
  config::Muscle gs;
  gs.name = "r_gs";
  gs.channel = 13;
  gs.function = config::MuscleFunction::controlled;
  gs.plane = config::Plane::ap;
  gs.direction = -1;
  gs.p_norm_us = 10;
  gs.p_max_us = 36;
  gs.amplitude_ma = 20.0;
  config::Muscle te;  // surface: 100 mA, so 10 µC caps PW at 100 µs below p_max 250
  te.name = "r_te";
  te.channel = 5;
  te.function = config::MuscleFunction::controlled;
  te.plane = config::Plane::ap;
  te.direction = -1;
  te.p_norm_us = 0;
  te.p_max_us = 250;
  te.amplitude_ma = 100.0;
  te.electrode = config::Electrode::surface;
  p.muscles = {gs, te};
  return p;
}

InterlockContext at(Nanos t) {
  InterlockContext c;
  c.now = t;
  return c;
}

// Walks the PW up to `target` within the slew limit so later checks start from there.
void settle(Interlock& il, Nanos& t, std::vector<double> target) {
  for (int i = 0; i < 200; ++i) {
    t += from_ms(10);
    il.apply(target, at(t));
  }
}

TEST(Interlock, ClampsToPmaxAndChargeCeiling) {
  const config::Profile p = two_muscle_profile();
  Interlock il(p);
  Nanos t = 0;
  settle(il, t, {1000.0, 1000.0});
  t += from_ms(10);
  const SafeStimCommand c = il.apply(std::vector<double>{1000.0, 1000.0}, at(t));
  EXPECT_EQ(c.channels()[0].pw_us, 36);   // p_max
  EXPECT_EQ(c.channels()[1].pw_us, 100);  // 10 µC / 100 mA
  EXPECT_TRUE(c.clamped());
  EXPECT_EQ(c.channels()[0].channel, 13);
  EXPECT_DOUBLE_EQ(c.channels()[1].amplitude_ma, 100.0);
}

TEST(Interlock, NonFiniteAndNegativeNeverReachTheStimulator) {
  const config::Profile p = two_muscle_profile();
  Interlock il(p);
  Nanos t = 0;
  settle(il, t, {20.0, 50.0});
  t += from_ms(10);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  SafeStimCommand c = il.apply(std::vector<double>{nan, -5.0}, at(t));
  EXPECT_EQ(c.channels()[0].pw_us, 20);  // NaN holds the last value instead of dropping
  EXPECT_LE(c.channels()[1].pw_us, 50);
  EXPECT_GE(c.channels()[1].pw_us, 0);
  EXPECT_TRUE(c.clamped());
  t += from_ms(10);
  c = il.apply(std::vector<double>{std::numeric_limits<double>::infinity(), 1e300}, at(t));
  EXPECT_EQ(c.channels()[0].pw_us, 20);
  EXPECT_LE(c.channels()[1].pw_us, 100);
}

TEST(Interlock, SlewLimitIsPerSecondNotPerTick) {
  const config::Profile p = two_muscle_profile();
  Interlock il(p);
  il.apply(std::vector<double>{0.0, 0.0}, at(0));
  // 10 ms at 2500 µs/s allows 25 µs.
  SafeStimCommand c = il.apply(std::vector<double>{36.0, 250.0}, at(from_ms(10)));
  EXPECT_EQ(c.channels()[0].pw_us, 25);
  EXPECT_EQ(c.channels()[1].pw_us, 25);
  // 20 ms later another 50 µs.
  c = il.apply(std::vector<double>{36.0, 250.0}, at(from_ms(30)));
  EXPECT_EQ(c.channels()[0].pw_us, 36);
  EXPECT_EQ(c.channels()[1].pw_us, 75);
}

TEST(Interlock, StimOffIsImmediateAndExemptFromSlew) {
  const config::Profile p = two_muscle_profile();
  Interlock il(p);
  Nanos t = 0;
  settle(il, t, {30.0, 90.0});
  t += from_ms(10);
  const SafeStimCommand c = il.apply(std::vector<double>{30.0, 90.0}, [&] { auto x = at(t); x.stim_off = true; return x; }());
  EXPECT_EQ(c.channels()[0].pw_us, 0);
  EXPECT_EQ(c.channels()[1].pw_us, 0);
}

TEST(Interlock, ZeroInSitOutsideRamps) {
  const config::Profile p = two_muscle_profile();
  Interlock il(p);
  const SafeStimCommand c =
      il.apply(std::vector<double>{5.0, 5.0}, [&] { auto x = at(from_ms(10)); x.zero_required = true; return x; }());
  EXPECT_EQ(c.channels()[0].pw_us, 0);
  EXPECT_EQ(c.channels()[1].pw_us, 0);
  EXPECT_TRUE(c.clamped());
}

TEST(Interlock, ClosedLoopFloorIsTheBaseline) {
  const config::Profile p = two_muscle_profile();
  Interlock il(p);
  Nanos t = 0;
  settle(il, t, {10.0, 0.0});
  const std::vector<double> baseline{10.0, 0.0};
  t += from_ms(10);
  const SafeStimCommand c = il.apply(std::vector<double>{2.0, 0.0},
                                     [&] { auto x = at(t); x.closed_loop = true; x.baseline_us = baseline; return x; }());
  EXPECT_EQ(c.channels()[0].pw_us, 10);
  ASSERT_FALSE(il.last_clamps().empty());
  EXPECT_EQ(il.last_clamps()[0].rule, ClampRule::below_closed_loop_floor);
}

// Issue 14: the closed-loop floor by controller. r_gs controlled (p_norm 10, joint_min 4);
// r_te postural here (p_norm 50, no joint_min: its joint floor is p_norm).
config::Profile mode_profile() {
  config::Profile p = two_muscle_profile();
  p.muscles[0].joint_min_us = 4;
  p.muscles[1].function = config::MuscleFunction::postural;
  p.muscles[1].plane.reset();
  p.muscles[1].p_norm_us = 50;
  return p;
}

std::vector<int> apply_floor(FloorMode mode, std::vector<double> request) {
  const config::Profile p = mode_profile();
  Interlock il(p);
  Nanos t = 0;
  settle(il, t, {10.0, 50.0});
  const std::vector<double> baseline{10.0, 50.0};
  InterlockContext x = at(t + from_ms(10));
  x.closed_loop = true;
  x.baseline_us = baseline;
  x.floor_mode = mode;
  const SafeStimCommand c = il.apply(request, x);
  return {c.channels()[0].pw_us, c.channels()[1].pw_us};
}

TEST(Interlock, ClosedLoopFloorDependsOnTheController) {
  // cop: the controlled muscle at its baseline, the postural one unbounded below.
  EXPECT_EQ(apply_floor(FloorMode::cop, {2.0, 40.0}), (std::vector<int>{10, 40}));
  // joint: every muscle at its joint_min_us (default p_norm).
  EXPECT_EQ(apply_floor(FloorMode::joint, {2.0, 40.0}), (std::vector<int>{4, 50}));
  EXPECT_EQ(apply_floor(FloorMode::joint, {6.0, 60.0}), (std::vector<int>{6, 60}));
  // a blend: the lower of the two floors on controlled muscles, none on postural ones.
  EXPECT_EQ(apply_floor(FloorMode::blend, {2.0, 40.0}), (std::vector<int>{4, 40}));
  EXPECT_EQ(closed_loop_floor_us(FloorMode::blend, true, 3.0, 4.0), 3.0);
  EXPECT_LT(closed_loop_floor_us(FloorMode::cop, false, 3.0, 4.0), 0.0);
}

TEST(Interlock, RefusesAJointFloorAbovePnorm) {
  config::Profile p = mode_profile();
  p.muscles[0].joint_min_us = 11;
  EXPECT_THROW(Interlock{p}, std::invalid_argument);
}

// The property in both modes: whatever is asked (NaN, inf, negative, huge), every emitted PW
// is within [0, ceiling] and, in closed loop, at or above the mode's floor unless it is rising
// toward it at the slew limit; the independent checker agrees on every tick.
TEST(Interlock, EveryModeKeepsItsFloorUnderRandomRequests) {
  const config::Profile p = mode_profile();
  const double joint_floor[] = {4.0, 50.0};
  const bool controlled[] = {true, false};
  std::uint64_t x = 0x9e3779b97f4a7c15ULL;
  auto next = [&] {  // xorshift64: reproducible, no library state
    x ^= x << 13;
    x ^= x >> 7;
    x ^= x << 17;
    return x;
  };
  for (const FloorMode mode : {FloorMode::cop, FloorMode::joint, FloorMode::blend}) {
    Interlock il(p);
    InvariantChecker oracle(p);
    Nanos t = 0;
    // The first command has no elapsed time, so no slew budget: start from a written 0.
    oracle.note_written(il.apply(std::vector<double>{0.0, 0.0}, at(t)));
    std::vector<int> prev{0, 0};
    int floored_ticks = 0;
    for (int k = 0; k < 5000; ++k) {
      t += from_ms(10);
      const double pick[] = {std::numeric_limits<double>::quiet_NaN(),
                             std::numeric_limits<double>::infinity(), -50.0, 1e9,
                             double(next() % 300), double(next() % 12)};
      const std::vector<double> request{pick[next() % 6], pick[next() % 6]};
      const std::vector<double> baseline{double(next() % 11), double(next() % 60)};
      InterlockContext c = at(t);
      c.closed_loop = next() % 4 != 0;
      c.baseline_us = baseline;
      c.floor_mode = mode;
      const SafeStimCommand out = il.apply(request, c);
      EXPECT_TRUE(oracle.check(out, c).empty()) << to_string(mode) << " tick " << k;
      oracle.note_written(out);
      for (std::size_t i = 0; i < 2; ++i) {
        const int pw = out.channels()[i].pw_us;
        EXPECT_GE(pw, 0);
        EXPECT_LE(pw, il.bounds()[i].ceiling_us);
        const double f = c.closed_loop ? closed_loop_floor_us(mode, controlled[i], baseline[i],
                                                              joint_floor[i])
                                       : -1.0;
        // What the mode means, spelled out independently of the shared rule:
        if (c.closed_loop && mode == FloorMode::joint) {
          EXPECT_EQ(f, joint_floor[i]);
        }
        if (c.closed_loop && !controlled[i] && mode != FloorMode::joint) {
          EXPECT_LT(f, 0.0);
        }
        if (f >= 0.0) {
          const int floor_pw = std::min(static_cast<int>(std::lround(f)), il.bounds()[i].ceiling_us);
          const bool rising_at_limit = pw - prev[i] == 25;
          EXPECT_TRUE(pw >= floor_pw || rising_at_limit)
              << to_string(mode) << " tick " << k << " muscle " << i << ": " << pw << " < " << floor_pw;
          ++floored_ticks;
        }
        prev[i] = pw;
      }
    }
    EXPECT_GT(floored_ticks, 1000) << to_string(mode);
  }
}

TEST(Interlock, AnInRangeRequestPassesUnchanged) {
  const config::Profile p = two_muscle_profile();
  Interlock il(p);
  Nanos t = 0;
  settle(il, t, {20.0, 40.0});
  t += from_ms(10);
  const SafeStimCommand c = il.apply(std::vector<double>{21.4, 40.6}, at(t));
  EXPECT_EQ(c.channels()[0].pw_us, 21);  // whole µs at the stimulator
  EXPECT_EQ(c.channels()[1].pw_us, 41);
  EXPECT_FALSE(c.clamped());
}

}  // namespace
}  // namespace stance::safety

namespace stance::safety {
namespace {

TEST(Interlock, RefusesAProfileItCannotStimulateSafely) {
  config::Profile p = two_muscle_profile();
  p.muscles[0].amplitude_ma = 25.0;  // intramuscular limit 20 mA
  EXPECT_THROW(Interlock{p}, std::invalid_argument);
  p = two_muscle_profile();
  p.muscles[1].amplitude_ma = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(Interlock{p}, std::invalid_argument);
  p = two_muscle_profile();
  p.limits.slew_limit_us_per_s = 0.0;
  EXPECT_THROW(Interlock{p}, std::invalid_argument);
}

TEST(Interlock, ShannonLimitLowersTheCeilingWhereTheAreaIsKnown) {
  config::Profile p = two_muscle_profile();
  // 10 mm^2 = 0.1 cm^2: Q <= sqrt(0.1 x 10^1.85) = 2.66 uC, at 20 mA that is 133 us; p_max is
  // 36, so make it 250 to see the Shannon ceiling.
  p.muscles[0].p_max_us = 250;
  p.muscles[0].electrode_area_mm2 = 10.0;
  Interlock il(p);
  const int ceiling = il.bounds()[0].ceiling_us;
  EXPECT_TRUE(config::within_shannon_limit(config::charge_per_phase_uc(20.0, ceiling), 10.0));
  EXPECT_FALSE(config::within_shannon_limit(config::charge_per_phase_uc(20.0, ceiling + 1), 10.0));
  EXPECT_EQ(ceiling, 133);
}

TEST(Interlock, ChargeCeilingIsExactAtTheBoundary) {
  const config::Profile p = two_muscle_profile();
  Interlock il(p);
  // r_te: 100 mA, 10 uC -> exactly 100 us passes the same comparison the re-check makes.
  EXPECT_EQ(il.bounds()[1].ceiling_us, 100);
  EXPECT_TRUE(charge_within_limits(il.bounds()[1], 100));
  EXPECT_FALSE(charge_within_limits(il.bounds()[1], 101));
}

TEST(Interlock, OffZeroesEveryChannelAndBecomesTheSlewReference) {
  const config::Profile p = two_muscle_profile();
  Interlock il(p);
  Nanos t = 0;
  settle(il, t, {30.0, 90.0});
  const SafeStimCommand off = il.off(t + from_ms(10));
  for (const ChannelCommand& c : off.channels()) EXPECT_EQ(c.pw_us, 0);
  // From 0, the next tick may rise 25 us only.
  const SafeStimCommand next = il.apply(std::vector<double>{30.0, 90.0}, at(t + from_ms(20)));
  EXPECT_EQ(next.channels()[1].pw_us, 25);
}

TEST(Interlock, HoldCommandIsTheBaselineWithinTheSlewBudgetOfTheWatchdogMargin) {
  const config::Profile p = two_muscle_profile();
  Interlock il(p);
  Nanos t = 0;
  settle(il, t, {36.0, 100.0});
  const std::vector<double> baseline{10.0, 0.0};
  InterlockContext ctx = at(t);
  // Written no earlier than 110 ms later: 2500 us/s allows 275 us, so the baseline is reached.
  SafeStimCommand hold = il.hold_command(baseline, ctx, t + from_ms(110));
  EXPECT_EQ(hold.channels()[0].pw_us, 10);
  EXPECT_EQ(hold.channels()[1].pw_us, 0);
  EXPECT_EQ(hold.stamp(), t + from_ms(110));
  // Written 20 ms later it may move 50 us only.
  il.refill_hold_command(baseline, ctx, t + from_ms(20), hold);
  EXPECT_EQ(hold.channels()[0].pw_us, 10);
  EXPECT_EQ(hold.channels()[1].pw_us, 50);
  // stim_off: the hold is zero, never a restart of stimulation.
  ctx.stim_off = true;
  il.refill_hold_command(baseline, ctx, t + from_ms(110), hold);
  EXPECT_EQ(hold.channels()[0].pw_us, 0);
  EXPECT_EQ(hold.channels()[1].pw_us, 0);
  // The interlock's own state is untouched by making hold commands.
  const SafeStimCommand next = il.apply(std::vector<double>{36.0, 100.0}, at(t + from_ms(10)));
  EXPECT_EQ(next.channels()[0].pw_us, 36);
  EXPECT_EQ(next.channels()[1].pw_us, 100);
  EXPECT_FALSE(next.clamped());
}

}  // namespace
}  // namespace stance::safety

namespace stance::safety {
namespace {

TEST(Interlock, AWatchdogHoldBecomesTheSlewReference) {
  const config::Profile p = two_muscle_profile();
  Interlock il(p);
  Nanos t = 0;
  settle(il, t, {36.0, 100.0});
  const std::vector<double> baseline{10.0, 0.0};
  const SafeStimCommand hold = il.hold_command(baseline, at(t), t + from_ms(110));
  il.note_written(hold);  // the watchdog wrote it; the loop resumes 10 ms after it
  const SafeStimCommand next = il.apply(std::vector<double>{36.0, 100.0}, at(t + from_ms(120)));
  EXPECT_EQ(next.channels()[0].pw_us, 35) << "from 10 us, 25 us per 10 ms";
  EXPECT_EQ(next.channels()[1].pw_us, 25);
}

}  // namespace
}  // namespace stance::safety
