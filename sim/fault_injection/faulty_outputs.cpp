#include "sim/fault_injection/faulty_outputs.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace stance::sim::faults {

namespace {
std::vector<FaultSpec> specs_of(const std::vector<ScheduledFault>& faults, TargetDevice device,
                                std::initializer_list<Mode> modes) {
  std::vector<FaultSpec> out;
  for (const ScheduledFault& f : faults) {
    if (f.spec.target.device != device) continue;
    if (std::find(modes.begin(), modes.end(), f.spec.mode) != modes.end()) out.push_back(f.spec);
  }
  return out;
}
}  // namespace

// --- stimulator ---------------------------------------------------------------------------

FaultyStimulator::FaultyStimulator(std::unique_ptr<drivers::Stimulator> inner, Subject& world,
                                   const std::vector<ScheduledFault>& faults)
    : Decorated(std::move(inner)),
      world_(world),
      faults_(specs_of(faults, TargetDevice::stimulator,
                       {Mode::channel_failure, Mode::status_error, Mode::readback_mismatch,
                        Mode::link_lost})) {}

drivers::IoResult FaultyStimulator::do_write(const safety::SafeStimCommand& command) {
  last_command_ = command;
  const drivers::IoResult r = inner_->write(command);
  if (r != drivers::IoResult::ok) return pass(r);
  // A failed channel's output stage delivers nothing, whatever it was told.
  std::vector<safety::ChannelCommand> dead;
  for (const FaultSpec& f : faults_) {
    if (f.mode == Mode::channel_failure && f.active_at(world_.now())) {
      dead.push_back({*f.target.channel, 0, 0.0});
    }
  }
  if (dead.empty()) return r;
  try {
    world_.apply_stimulation(dead);
  } catch (const std::invalid_argument& e) {
    return fail(std::string("injected channel failure: ") + e.what());
  }
  return r;
}

drivers::IoResult FaultyStimulator::do_read(StimulatorStatus& status) {
  const drivers::IoResult r = inner_->read(status);
  if (r != drivers::IoResult::ok) return pass(r);
  const Nanos now = world_.now();
  for (const FaultSpec& f : faults_) {
    if (!f.active_at(now)) continue;
    if (f.mode == Mode::status_error && !f.target.channel) {
      status.device_error = true;
      status.device_error_reason = "injected status error";
    }
    if (f.mode == Mode::link_lost) {
      status.link_lost = true;
      status.link_lost_reason = "injected link loss";
    }
    for (ChannelStatus& c : status.channels) {
      if (!hits(f, c.channel)) continue;
      switch (f.mode) {
        case Mode::channel_failure:
          c.state = ChannelState::output_error;
          c.applied_pw_us = 0;
          c.applied_amplitude_ma = 0.0;
          break;
        case Mode::status_error:
          if (f.target.channel) c.state = ChannelState::electrode_error;
          break;
        case Mode::readback_mismatch: {
          const double diff = f.magnitude.value_or(kDefaultReadbackMismatchUs);
          c.applied_pw_us = std::max(0, c.applied_pw_us + static_cast<int>(std::lround(diff)));
          break;
        }
        default: break;
      }
    }
  }
  return r;
}

// --- actuator -----------------------------------------------------------------------------

FaultyActuator::FaultyActuator(std::unique_ptr<drivers::PerturbationActuator> inner,
                               const Subject& world, const std::vector<ScheduledFault>& faults)
    : Decorated(std::move(inner)),
      world_(world),
      faults_(specs_of(faults, TargetDevice::actuator, {Mode::fault})) {
  for (const FaultSpec& f : specs_of(faults, TargetDevice::actuator, {Mode::stuck_pulling})) {
    stuck_.push_back({f, false});
  }
}

drivers::IoResult FaultyActuator::do_play(const PullProfile& pull) {
  const Nanos now = world_.now();
  for (const FaultSpec& f : faults_) {
    if (f.active_at(now)) return fail("play refused: actuator faulted (injected fault)");
  }
  return pass(inner_->play(pull));
}

void FaultyActuator::engage_stuck_pulls(Nanos now) {
  for (StuckPull& s : stuck_) {
    if (s.engaged || !s.spec.active_at(now)) continue;
    ActuatorStatus st;
    if (inner_->read(st) != drivers::IoResult::ok || st.busy) continue;  // try next tick
    PullProfile pull;
    pull.direction = s.spec.direction.value_or(PullDirection::fo);
    pull.peak_n = *s.spec.magnitude;
    // Held until the fault ends (a day when it lasts to the end of the run), with the
    // protocol's 100 ms rise and fall.
    const Nanos end = s.spec.duration ? s.spec.onset + *s.spec.duration
                                      : now + from_seconds(24.0 * 3600.0);
    pull.shape.dwell = std::max<Nanos>(end - now - pull.shape.rise - pull.shape.fall, from_ms(1));
    s.engaged = inner_->play(pull) == drivers::IoResult::ok;
  }
}

drivers::IoResult FaultyActuator::do_read(ActuatorStatus& status) {
  const Nanos now = world_.now();
  engage_stuck_pulls(now);
  const drivers::IoResult r = inner_->read(status);
  if (r != drivers::IoResult::ok) return pass(r);
  for (const FaultSpec& f : faults_) {
    if (f.active_at(now)) status.fault = true;
  }
  return r;
}

}  // namespace stance::sim::faults
