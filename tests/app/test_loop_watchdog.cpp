// The watchdog thread of a paced simulated session (app/loop_watchdog.hpp), as `stance run
// --paced` wires it: the session ticks in real time, then its thread stops ticking for 300 ms
// (what a blocked terminal or a slow disk does to the loop). The watchdog's thread must hold
// the loop's baseline on the simulated stimulator meanwhile, and the loop, once it resumes,
// must latch fault with hold_baseline, watchdog_expired. Bounds are generous (loaded CI,
// ThreadSanitizer).
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "app/loop_watchdog.hpp"
#include "app/sim_session.hpp"
#include "config/load.hpp"
#include "safety/watchdog_thread.hpp"
#include "states/types.hpp"

namespace stance::app {
namespace {

TEST(LoopWatchdog, APausedPacedSimSessionIsHeldAtItsBaselineAndFaultsOnResume) {
  config::Profile profile = config::load_profile_by_name("S1");
  profile.control.sit_to_stand_s = 0.3;  // standing at the erect baseline within the test
  SimSession session(profile, sim::SimOptions{}, LoopOptions{});
  const Nanos origin = safety::WatchdogThread::monotonic_now();
  const auto clock = [origin] { return safety::WatchdogThread::monotonic_now() - origin; };
  LoopWatchdog watchdog(session.loop(), clock);
  const auto pace_to = [&](Nanos t) {
    std::this_thread::sleep_until(std::chrono::steady_clock::time_point(std::chrono::nanoseconds(origin + t)));
  };

  while (session.next_time() <= from_seconds(0.8)) {
    const Nanos t = session.next_time();
    pace_to(t);
    watchdog.before_tick();
    const TickRecord& rec =
        session.step(t == 0 ? states::parse_command("stand").command : std::nullopt);
    watchdog.after_tick();
    ASSERT_NE(rec.state, states::State::fault) << "no fault while the loop keeps time";
  }
  ASSERT_EQ(session.loop().decision().state, states::State::stand);
  const std::vector<safety::ChannelCommand> hold = session.loop().hold_command().channels();
  ASSERT_EQ(watchdog.firings(), 0u);

  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // the loop stalls
  StimulatorStatus applied;
  {
    const std::unique_lock lock = session.loop().lock_stimulator();
    applied = session.world().stimulator_status();
  }
  ASSERT_EQ(applied.channels.size(), hold.size());
  for (std::size_t i = 0; i < hold.size(); ++i) {
    EXPECT_EQ(applied.channels[i].applied_pw_us, hold[i].pw_us) << "channel " << hold[i].channel;
  }

  watchdog.before_tick();
  const TickRecord& resumed = session.step(std::nullopt);
  watchdog.after_tick();
  EXPECT_EQ(watchdog.firings(), 1u);
  EXPECT_EQ(resumed.state, states::State::fault);
  EXPECT_EQ(resumed.action, safety::FaultAction::hold_baseline);
  EXPECT_NE(resumed.active_flags.find("watchdog_expired"), std::string::npos) << resumed.active_flags;
  // Catching up (ticks back to back, their scheduled times still behind the clock) does not
  // fire it again: the deadline runs from when a tick ran, and 30 ms is well inside it. (Ten
  // ticks are 100 ms of schedule, so their scheduled times stay ~200 ms behind the clock.)
  for (int i = 0; i < 10; ++i) {
    watchdog.before_tick();
    session.step(std::nullopt);
    watchdog.after_tick();
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(30));
  watchdog.before_tick();
  EXPECT_EQ(watchdog.firings(), 1u);
  EXPECT_EQ(session.loop().decision().state, states::State::fault) << "latched until ack";
}

}  // namespace
}  // namespace stance::app
