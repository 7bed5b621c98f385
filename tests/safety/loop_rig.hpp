#pragma once
// The real app::ControlLoop on fake drivers, stepped in virtual time with inputs drawn by
// RandomInputs: the whole tick as it runs in `stance run`, with random sensors, commands,
// e-stop presses, overruns and stalls that fire the loop's watchdog.
#include "app/control_loop.hpp"
#include "fake_drivers.hpp"
#include "random_inputs.hpp"
#include "tick_assertions.hpp"

namespace stance::safety::testing {

class LoopRig {
 public:
  LoopRig(std::uint64_t seed, const config::Profile& profile);
  const TickObservation& tick();
  RandomInputs& inputs() { return inputs_; }
  const Bench& bench() const { return bench_; }
  const app::ControlLoop& loop() const { return loop_; }
  int watchdog_firings() const { return watchdog_firings_; }

 private:
  void stall();  // the loop misses 15 ticks; the watchdog is polled at each

  const config::Profile& profile_;
  RandomInputs inputs_;
  Bench bench_;
  drivers::DriverSet drivers_;
  FakeEstop estop_;
  app::ControlLoop loop_;
  InvariantChecker oracle_;
  Nanos now_ = 0;
  int watchdog_firings_ = 0;
  TickObservation r_;
};

}  // namespace stance::safety::testing
