#pragma once
// The watchdog of a paced simulated session on its own thread (safety/watchdog_thread.hpp),
// wired to the ControlLoop: after each tick it is kicked with the loop's hold-baseline
// command; if the next tick is late by the margin (config/safety.toml watchdog_margin_s) it
// writes that command through the loop's stimulator lock, and the next tick reports the
// firing (watchdog_expired, hold_baseline). What stalls the loop in a paced run (a blocked
// terminal, a slow disk under --record, the scheduler) then cannot leave the last feedback
// command on the muscles.
//
// A CAN session has no such thread: the CAN stack is not shared between threads, and the
// stimulator's own keep-alive (100 ms, docs/can_protocol.md) is the independent watchdog
// there, on the device, which also covers the whole host stalling.
#include "app/control_loop.hpp"
#include "safety/watchdog_thread.hpp"

namespace stance::app {

class LoopWatchdog {
 public:
  // `clock`: the paced loop's time line (the tick times it is given), thread-safe.
  LoopWatchdog(ControlLoop& loop, safety::WatchdogThread::Clock clock);

  // Before the tick: a firing since the last tick is handed to the loop.
  void before_tick();
  // After the tick, at the clock's now: the deadline moves to now + period + margin (now,
  // not the tick's scheduled time, so the ticks that catch up after a stall do not fire it
  // again).
  void after_tick();
  std::uint64_t firings() const { return firings_; }

 private:
  ControlLoop& loop_;
  safety::WatchdogThread::Clock clock_;
  safety::WatchdogThread thread_;
  std::uint64_t firings_ = 0;
};

}  // namespace stance::app
