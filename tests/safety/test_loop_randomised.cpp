// The randomised test on the real ControlLoop (app/control_loop.cpp) with fake drivers:
// random commands, sensor values (NaN, huge, negative), e-stop presses, overruns and loop
// stalls the watchdog catches. After every tick every interlock invariant holds on what
// reached the stimulator and no fault has cleared without an ack.
#include <cstdlib>

#include "config/load.hpp"
#include "loop_rig.hpp"

namespace stance::safety::testing {
namespace {

int sequences(int fallback) {
  const char* env = std::getenv("STANCE_RANDOM_SEQUENCES");
  return env ? std::max(1, std::atoi(env)) : fallback;
}

TEST(LoopRandomised, InvariantsHoldAndNoFaultClearsWithoutAck) {
  const config::Profile profile = config::load_profile_by_name("S1");
  Totals totals;
  int firings = 0;
  const int n = sequences(1000);
  for (int seq = 0; seq < n; ++seq) {
    const std::uint64_t seed = 5000 + static_cast<std::uint64_t>(seq);
    LoopRig rig(seed, profile);
    for (int tick = 0; tick < 600; ++tick) {
      if (rig.inputs().one_in(100)) rig.inputs().randomise(rig.bench().sensors);
      check_tick(profile, rig.tick(), totals, seed, tick);
      if (::testing::Test::HasFatalFailure()) return;
    }
    firings += rig.watchdog_firings();
  }
  expect_coverage(totals, n, "ControlLoop");
  std::printf("  watchdog firings during stalls: %d\n", firings);
  EXPECT_GT(firings, n / 50);
}

TEST(LoopSafety, StandIsAcceptedAtTheFirstTickOnTaredPlates) {
  const config::Profile profile = config::load_profile_by_name("S1");
  Bench bench(profile);
  drivers::DriverSet drivers = make_fake_drivers(bench);
  app::ControlLoop loop(profile, drivers, app::LoopOptions{});
  bench.sensors.sample(0, false);
  loop.tick(0, states::parse_command("stand").command);
  EXPECT_EQ(loop.decision().state, states::State::stand) << loop.decision().why.text;
  EXPECT_EQ(loop.last().active_flags, "");
}

TEST(LoopSafety, AFailedPreStandCheckRefusesStandWithItsName) {
  const config::Profile profile = config::load_profile_by_name("S1");
  Bench bench(profile);
  bench.sensors.stim.channels[2].state = ChannelState::electrode_error;
  drivers::DriverSet drivers = make_fake_drivers(bench);
  app::ControlLoop loop(profile, drivers, app::LoopOptions{});
  bench.sensors.sample(0, false);
  loop.tick(0, states::parse_command("stand").command);
  EXPECT_EQ(loop.decision().state, states::State::sit);
  ASSERT_FALSE(loop.events().empty());
  EXPECT_EQ(loop.events().back().why.code, states::ReasonCode::refused_pre_stand_check);
  EXPECT_EQ(loop.events().back().why.text.rfind("pre-stand check failed: electrode_error: stimulator channel", 0), 0u)
      << loop.events().back().why.text;
}

TEST(LoopSafety, EstopInputStopsStimulationInTheSameTickAndIsRecorded) {
  const config::Profile profile = config::load_profile_by_name("S1");
  Bench bench(profile);
  drivers::DriverSet drivers = make_fake_drivers(bench);
  FakeEstop estop(bench);
  estop.configure();
  estop.activate();
  app::ControlLoop loop(profile, drivers, app::LoopOptions{});
  loop.attach_estop_input(&estop);
  Nanos t = 0;
  for (; t < from_seconds(4.0); t += kTick) {
    bench.now = t;
    bench.sensors.sample(t, loop.decision().state != states::State::sit);
    loop.tick(t, t == 0 ? states::parse_command("stand").command : std::nullopt);
  }
  ASSERT_EQ(loop.decision().state, states::State::stand);
  ASSERT_GT(bench.last_written()->channels()[0].pw_us + bench.last_written()->channels()[5].pw_us, 0);
  bench.estop_pressed = true;
  bench.sensors.sample(t, true);
  const app::TickRecord& rec = loop.tick(t, std::nullopt);
  EXPECT_EQ(rec.state, states::State::fault);
  EXPECT_EQ(rec.action, FaultAction::stim_off);
  const std::optional<SafeStimCommand> written = bench.last_written();
  ASSERT_TRUE(written.has_value());
  for (const ChannelCommand& c : written->channels()) EXPECT_EQ(c.pw_us, 0);
  EXPECT_EQ(rec.active_flags, "estop_input");
  EXPECT_EQ(loop.decision().why.text, "estop_input: e-stop input: button pressed");
}

TEST(LoopSafety, AnUnheardEstopInputIsAnEstop) {
  const config::Profile profile = config::load_profile_by_name("S1");
  Bench bench(profile);
  drivers::DriverSet drivers = make_fake_drivers(bench);
  FakeEstop estop(bench);  // never activated: a read is refused, the button cannot be heard
  app::ControlLoop loop(profile, drivers, app::LoopOptions{});
  loop.attach_estop_input(&estop);
  bench.sensors.sample(0, false);
  loop.tick(0, std::nullopt);
  EXPECT_EQ(loop.decision().state, states::State::fault);
  EXPECT_EQ(loop.decision().action, FaultAction::stim_off);
}

}  // namespace
}  // namespace stance::safety::testing
