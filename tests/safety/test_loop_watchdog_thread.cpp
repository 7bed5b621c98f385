// End to end with real threads: the real ControlLoop ticks at 100 Hz on the monotonic clock
// with a WatchdogThread beside it; one tick stalls for 300 ms inside a driver read. The
// watchdog thread must write the loop's hold-baseline command through the stimulator within
// the configured margin of the missed deadline (issue 4), and the loop, when it resumes, must
// latch fault with hold_baseline. Bounds are generous: loaded CI machines, ThreadSanitizer.
#include <chrono>
#include <thread>

#include "app/control_loop.hpp"
#include "config/load.hpp"
#include "fake_drivers.hpp"
#include "safety/watchdog_thread.hpp"

namespace stance::safety::testing {
namespace {

TEST(LoopWatchdogThread, A300msStallInsideATickIsHeldWithinTheMargin) {
  config::Profile profile = config::load_profile_by_name("S1");
  profile.control.sit_to_stand_s = 0.3;  // standing at the erect baseline within the test
  Bench bench(profile);
  bench.clock = &WatchdogThread::monotonic_now;
  drivers::DriverSet drivers = make_fake_drivers(bench);
  app::LoopOptions options;
  app::ControlLoop loop(profile, drivers, options);
  const WatchdogConfig wd{kTick, options.safety.watchdog_margin};
  WatchdogThread watchdog(wd, [&](const SafeStimCommand& hold) { loop.write_from_watchdog(hold); });

  const std::thread::id control_thread = std::this_thread::get_id();
  constexpr int kStallTick = 80;  // 0.8 s: standing at the erect baseline
  Nanos stalled_tick_start = 0, stall_end = 0;
  bool stall = false;
  bench.on_plate_read = [&] {
    if (!stall) return;
    stall = false;
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    stall_end = WatchdogThread::monotonic_now();
  };
  std::vector<int> erect_baseline;
  std::optional<app::TickRecord> after_stall;
  Nanos next = WatchdogThread::monotonic_now();
  const Nanos start = next;
  for (int tick = 0; tick < 100; ++tick) {
    std::this_thread::sleep_until(std::chrono::steady_clock::time_point(std::chrono::nanoseconds(next)));
    if (auto f = watchdog.take_firing()) loop.note_watchdog_firing(f->firing, f->written);
    // The loop runs on virtual time offset from start, the watchdog on the same clock.
    const Nanos now = WatchdogThread::monotonic_now();
    bench.now = now;
    bench.sensors.sample(now, loop.decision().state != states::State::sit);
    stall = tick == kStallTick;
    if (stall) stalled_tick_start = now;
    const app::TickRecord& rec = loop.tick(now, tick == 0 ? states::parse_command("stand").command
                                                          : std::nullopt);
    if (tick == kStallTick - 1) {
      ASSERT_EQ(rec.state, states::State::stand) << loop.decision().why.text;
      ASSERT_FALSE(rec.ramp);
      for (const ChannelCommand& c : loop.hold_command().channels()) erect_baseline.push_back(c.pw_us);
    }
    if (tick == kStallTick + 1) after_stall = rec;
    watchdog.kick(WatchdogThread::monotonic_now(), loop.hold_command());
    next = std::max(next + kTick, WatchdogThread::monotonic_now());
  }
  (void)start;

  std::vector<WrittenCommand> from_watchdog;
  for (const WrittenCommand& w : bench.log()) {
    if (w.by != control_thread) from_watchdog.push_back(w);
  }
  ASSERT_EQ(from_watchdog.size(), 1u) << "one hold for one stall";
  // The tick before the stall kicked the watchdog at about stalled_tick_start - 10 ms; the
  // stalled tick is late from stalled_tick_start + 10 ms on.
  const Nanos late = from_watchdog[0].at - stalled_tick_start;
  std::printf("watchdog wrote hold_baseline %.1f ms after the stalled tick began (deadline %.0f ms, "
              "margin %.0f ms)\n",
              to_seconds(late) * 1e3, to_seconds(wd.period) * 1e3, to_seconds(wd.margin) * 1e3);
  EXPECT_LE(late, wd.period + wd.margin + from_ms(60));
  EXPECT_GE(late, wd.margin - from_ms(20)) << "not before the margin";
  EXPECT_LT(from_watchdog[0].at, stall_end) << "during the stall";
  ASSERT_EQ(from_watchdog[0].command.channels().size(), erect_baseline.size());
  for (std::size_t i = 0; i < erect_baseline.size(); ++i) {
    EXPECT_EQ(from_watchdog[0].command.channels()[i].pw_us, erect_baseline[i]) << i;
  }
  // The loop learned of it: fault, hold_baseline, watchdog_expired in the recording.
  ASSERT_TRUE(after_stall.has_value());
  EXPECT_EQ(after_stall->state, states::State::fault);
  EXPECT_EQ(after_stall->action, FaultAction::hold_baseline);
  EXPECT_NE(after_stall->active_flags.find("watchdog_expired"), std::string::npos)
      << after_stall->active_flags;
  EXPECT_EQ(loop.decision().state, states::State::fault) << "latched until ack";
}

}  // namespace
}  // namespace stance::safety::testing
