// Rung 2's rise settles a copy of the subject into the posture the stimulation holds
// (sim/mujoco/README.md, "The rise"). That work is spread over the rise's physics steps, so a
// control tick never carries a whole 2 s settle: a paced run (stance run --paced --model 3d)
// holds the stimulator lock for each advance_to and must keep its 10 ms ticks. These tests
// count engine steps (MujocoSubject::engine_steps()), never wall time, and check that the
// spread settle stays deterministic: the same physics steps, whatever the pacing, and a
// snapshot taken mid-rise continues as the original does.
#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <memory>

#include "sim/mujoco/mujoco_subject.hpp"
#include "tests/sim_mujoco/mujoco_test_support.hpp"

namespace stance::sim::test {
namespace {

constexpr Nanos kTick = 10'000'000;  // app/sim_session.cpp's 100 Hz control tick
constexpr Nanos kRise = 3'000'000'000;

// Bit-for-bit equality of what the rest of stance sees of the subject.
void expect_same(const Truth& a, const Truth& b, const char* when) {
  EXPECT_EQ(a.phase, b.phase) << when;
  EXPECT_EQ(a.com_m.x, b.com_m.x) << when;
  EXPECT_EQ(a.com_m.y, b.com_m.y) << when;
  EXPECT_EQ(a.com_m.z, b.com_m.z) << when;
  EXPECT_EQ(a.cop_m.x, b.cop_m.x) << when;
  EXPECT_EQ(a.cop_m.y, b.cop_m.y) << when;
  EXPECT_EQ(a.plates_fz_n, b.plates_fz_n) << when;
  EXPECT_EQ(a.walker_force_n.x, b.walker_force_n.x) << when;
  EXPECT_EQ(a.walker_force_n.z, b.walker_force_n.z) << when;
  EXPECT_EQ(a.trunk_pitch_rad, b.trunk_pitch_rad) << when;
}

TEST(MujocoRiseSettle, NoControlTickOfTheRiseDoesMoreThanABoundedNumberOfEngineSteps) {
  const config::Profile p = subject("S1");
  const auto stim = baseline(p);
  MujocoSubject s(p, SimOptions{});
  ASSERT_EQ(s.physics_step(), 1'000'000);  // the bounds below are in 1 kHz steps
  s.apply_stimulation(stim);
  s.begin_rise(0, kRise);
  // A 10 ms tick: 10 physics steps of the rise, each advancing the settling copy 4 of its own
  // steps, plus the 50 weld steps of a settle that starts in this tick. A whole 2 s settle in
  // one tick (2050 steps) is what this forbids.
  constexpr std::uint64_t kMaxStepsPerTick = 10 * 4 + 50;
  std::uint64_t before = s.engine_steps();
  std::uint64_t most = 0;
  for (Nanos t = kTick; t <= kRise + from_seconds(1.0); t += kTick) {
    s.advance_to(t);
    const std::uint64_t steps = s.engine_steps() - before;
    EXPECT_LE(steps, kMaxStepsPerTick) << "tick ending at " << to_seconds(t) << " s";
    most = std::max(most, steps);
    before = s.engine_steps();
    if (t == kRise) {
      // Six settles ran (started at 0, 0.5, ..., 2.5 s), each 50 weld steps and 2 s standing:
      // the work was done, only spread.
      EXPECT_EQ(s.engine_steps(), 6u * (50u + 2000u));
      EXPECT_EQ(s.truth().phase, SubjectPhase::standing);
      // Released from the last settle with the arms already carrying their steady load (a
      // release from the reference posture starts them unloaded).
      EXPECT_GT(s.truth().walker_force_n.z, 20.0);
    }
    s.apply_stimulation(stim);
  }
  EXPECT_GT(most, 40u) << "the settle's steps are counted";
  EXPECT_FALSE(s.truth().fallen) << s.truth().fall_reason;
  EXPECT_EQ(s.truth().phase, SubjectPhase::standing);
}

TEST(MujocoRiseSettle, HowTimeIsSlicedIntoAdvanceToCallsChangesNoBit) {
  const config::Profile p = subject("S1");
  const auto stim = baseline(p);
  SimOptions o;  // postural and sensor noise on: their streams must line up too
  o.seed = 7;
  MujocoSubject ticks(p, o), uneven(p, o);
  for (MujocoSubject* s : {&ticks, &uneven}) {
    s->apply_stimulation(stim);
    s->begin_rise(0, kRise);
  }
  // One in 10 ms ticks; the other in 1, 3, 7 and 13 ms slices that cross the ticks, the
  // settles' starts and ends and the release at odd places.
  const std::array<Nanos, 4> slices{from_ms(1), from_ms(3), from_ms(7), from_ms(13)};
  std::size_t k = 0;
  for (Nanos t = from_ms(500); t <= from_seconds(4.0); t += from_ms(500)) {
    while (ticks.now() < t) ticks.advance_to(ticks.now() + kTick);
    while (uneven.now() < t) uneven.advance_to(std::min(t, uneven.now() + slices[k++ % 4]));
    ASSERT_EQ(ticks.now(), uneven.now());
    EXPECT_EQ(ticks.engine_steps(), uneven.engine_steps()) << to_seconds(t) << " s";
    expect_same(ticks.truth(), uneven.truth(), "at a common time");
  }
  EXPECT_EQ(ticks.truth().phase, SubjectPhase::standing) << ticks.truth().fall_reason;
}

TEST(MujocoRiseSettle, ASnapshotTakenMidRiseContinuesItsOwnSettleAsTheOriginalDoes) {
  const config::Profile p = subject("S1");
  const auto stim = baseline(p);
  MujocoSubject s(p, SimOptions{});
  s.apply_stimulation(stim);
  s.begin_rise(0, kRise);
  s.advance_to(from_ms(1230));  // a settle in progress (started at 1.0 s)
  const std::unique_ptr<MujocoSubject> copy = s.snapshot();
  // Every tick: what the rise shows comes from its settles, one of them in progress at the
  // snapshot; the copy must continue a settle of its own, not advance the original's too.
  for (Nanos t = from_ms(1240); t <= from_seconds(4.0); t += kTick) {
    s.advance_to(t);
    copy->advance_to(t);
    expect_same(s.truth(), copy->truth(), "after a tick");
    if (::testing::Test::HasFailure()) break;
  }
  EXPECT_EQ(s.truth().phase, SubjectPhase::standing) << s.truth().fall_reason;
}

}  // namespace
}  // namespace stance::sim::test
