#include "app/sim_session.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "sim/make_subject.hpp"

namespace stance::app {

Nanos control_period(double rate_hz) {
  return static_cast<Nanos>(std::llround(1e9 / rate_hz));
}

SimSession::SimSession(const config::Profile& profile, const sim::SimOptions& sim_options,
                       const LoopOptions& loop_options, const DriverDecorator& decorate)
    : profile_(profile),
      world_(sim::make_subject(profile, sim_options)),
      drivers_(sim::make_sim_drivers(*world_)),
      period_(control_period(profile.control.rate_hz)) {
  if (decorate) decorate(drivers_, *world_);
  std::string error;
  if (drivers_.bring_up(error) != drivers::IoResult::ok) {
    throw std::runtime_error("simulated drivers failed to start: " + error);
  }
  // The frozen-sensor checks expect sensor noise (safety/sensor_checks.hpp): a simulation run
  // with its noise switched off would trip them, so they are off with it.
  LoopOptions options = loop_options;
  if (sim_options.sensor_noise_scale == 0.0) {
    options.safety.plates.frozen_samples = 0;
    options.safety.walker.frozen_samples = 0;
    options.safety.joints.frozen_samples = 0;
  }
  loop_ = std::make_unique<ControlLoop>(profile, drivers_, options);
}

const TickRecord& SimSession::step(const std::optional<states::Command>& command) {
  now_ = static_cast<Nanos>(ticks_) * period_;
  ++ticks_;
  {
    // A watchdog thread (app/loop_watchdog.hpp) may write the stimulator meanwhile.
    const std::unique_lock lock = loop_->lock_stimulator();
    world_->advance_to(now_);
  }
  const states::State before = loop_->decision().state;
  const bool ramp_before = loop_->decision().ramp;
  const TickRecord& rec = loop_->tick(now_, command);
  follow_transitions(before, ramp_before);
  world_->set_posture_target_mm(rec.target_mm);
  return rec;
}

bool SimSession::stall_tick() {
  now_ = static_cast<Nanos>(ticks_) * period_;
  ++ticks_;
  world_->advance_to(now_);
  return loop_->poll_watchdog(now_);
}

void SimSession::follow_transitions(states::State before, bool ramp_before) {
  const states::Decision& d = loop_->decision();
  const bool ramp_started = d.ramp && d.ramp_start == now_;
  (void)ramp_before;
  if (!ramp_started) return;
  // sit -> stand: the subject rises with the sit-to-stand ramp (a transfer the staff watch).
  if (before == states::State::sit && d.state == states::State::stand) {
    world_->begin_rise(now_, d.ramp_duration);
    return;
  }
  // A ramp down to zero (stand-to-sit, or a fault's controlled sit): the subject is lowered
  // into the chair as stimulation fades.
  const bool ramping_to_zero =
      std::all_of(d.baseline_to_us.begin(), d.baseline_to_us.end(),
                  [](double pw) { return pw == 0.0; });
  if (ramping_to_zero && before != states::State::sit) {
    world_->begin_sit(now_, d.ramp_duration);
  }
}

}  // namespace stance::app
