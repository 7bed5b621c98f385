#include "app/loop_watchdog.hpp"

namespace stance::app {

LoopWatchdog::LoopWatchdog(ControlLoop& loop, safety::WatchdogThread::Clock clock)
    : loop_(loop),
      clock_(clock),
      thread_(
          loop.watchdog_config(),
          [&loop](const safety::SafeStimCommand& hold) { loop.write_from_watchdog(hold); },
          std::move(clock)) {}

void LoopWatchdog::before_tick() {
  if (std::optional<safety::WatchdogThreadFiring> f = thread_.take_firing()) {
    ++firings_;
    loop_.note_watchdog_firing(f->firing, f->written);
  }
}

void LoopWatchdog::after_tick() { thread_.kick(clock_(), loop_.hold_command()); }

}  // namespace stance::app
