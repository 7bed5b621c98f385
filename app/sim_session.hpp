#pragma once
// The composition for a simulated session: the simulated subject behind the same driver
// interfaces as hardware, the control loop, and lock-step virtual time. It also plays the
// parts of the people in the room that the two-plane model cannot: the subject rises from
// and sits back into the chair when the supervisor starts those ramps, and watches the
// display's target (their arms follow it).
#include <functional>
#include <memory>
#include <optional>

#include "app/control_loop.hpp"
#include "app/session.hpp"
#include "config/profile.hpp"
#include "sim/sim_drivers.hpp"
#include "sim/subject.hpp"

namespace stance::app {

// Called once with the simulated drivers before they are brought up, to put decorators in
// front of them (fault injection, sim/fault_injection/): it may replace any driver in the set.
using DriverDecorator = std::function<void(drivers::DriverSet&, sim::Subject&)>;

class SimSession final : public Session {
 public:
  SimSession(const config::Profile& profile, const sim::SimOptions& sim_options,
             const LoopOptions& loop_options, const DriverDecorator& decorate = {});

  // Advances the subject to the next tick's time and runs the tick.
  const TickRecord& step(const std::optional<states::Command>& command) override;
  // The next tick's time passes without the loop running (an injected control-loop stall):
  // the subject moves on and the stimulator keeps its last command. now() is that time. The
  // watchdog is polled at that virtual time, as its own thread would poll it; true when it
  // fired now and wrote its hold-baseline command.
  bool stall_tick();

  Nanos now() const { return now_; }
  Nanos next_time() const override { return static_cast<Nanos>(ticks_) * period_; }
  Nanos period() const { return period_; }
  ControlLoop& loop() { return *loop_; }
  const ControlLoop& loop() const override { return *loop_; }
  bool subject_fell() const override { return world_->truth().fallen; }
  sim::Subject& world() { return *world_; }
  const sim::Subject& world() const { return *world_; }

 private:
  void follow_transitions(states::State before, bool ramp_before);

  const config::Profile& profile_;
  std::unique_ptr<sim::Subject> world_;
  drivers::DriverSet drivers_;
  std::unique_ptr<ControlLoop> loop_;
  Nanos period_ = 0;
  Nanos now_ = 0;
  std::uint64_t ticks_ = 0;
};

// Control period for a rate in Hz, rounded to whole nanoseconds.
Nanos control_period(double rate_hz);

}  // namespace stance::app
