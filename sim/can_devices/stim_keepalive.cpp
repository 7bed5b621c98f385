#include "sim/can_devices/stim_keepalive.hpp"

namespace stance::sim::can_devices {

using can::stim::StimMode;

void StimKeepAlive::start(Nanos now) {
  mode_ = StimMode::normal;
  armed_ = false;
  last_heartbeat_ = now;
  last_command_ = now;
  trip_reason_.clear();
}

void StimKeepAlive::stop() {
  mode_ = StimMode::idle;
  armed_ = false;
}

bool StimKeepAlive::on_command(Nanos t) {
  if (mode_ != StimMode::normal) return false;
  armed_ = true;
  last_command_ = t;
  return true;
}

StimMode StimKeepAlive::update(Nanos now) {
  if (mode_ == StimMode::normal && armed_) {
    if (now - last_heartbeat_ > times_.heartbeat_timeout) {
      trip_reason_ = "controller heartbeat missing for " +
                     std::to_string((now - last_heartbeat_) / 1'000'000) + " ms";
    } else if (now - last_command_ > times_.command_timeout) {
      trip_reason_ = "no command for " + std::to_string((now - last_command_) / 1'000'000) + " ms";
    }
    if (!trip_reason_.empty()) {
      mode_ = StimMode::keepalive_hold;
      tripped_at_ = now;
    }
  }
  if (mode_ == StimMode::keepalive_hold && now - tripped_at_ >= times_.hold) {
    mode_ = StimMode::keepalive_ramp;
  }
  if (mode_ == StimMode::keepalive_ramp && now - tripped_at_ >= times_.hold + times_.ramp) {
    mode_ = StimMode::keepalive_off;
  }
  return mode_;
}

double StimKeepAlive::hold_fraction(Nanos now) const {
  switch (mode_) {
    case StimMode::keepalive_hold: return 1.0;
    case StimMode::keepalive_ramp: {
      const double into = to_seconds(now - tripped_at_ - times_.hold) / to_seconds(times_.ramp);
      return into >= 1.0 ? 0.0 : (into <= 0.0 ? 1.0 : 1.0 - into);
    }
    case StimMode::keepalive_off:
    case StimMode::idle:
    case StimMode::normal: return 0.0;
  }
  return 0.0;
}

}  // namespace stance::sim::can_devices
