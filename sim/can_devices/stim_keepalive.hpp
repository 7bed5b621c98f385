#pragma once
// The stimulator's keep-alive (docs/can_protocol.md): the only protection when the host dies
// while someone stands. Armed by the first command after NMT start; tripped when the
// controller's heartbeat is missing for longer than its consumer time, or no command came for
// the command timeout. Then it holds the keep-alive baseline for `hold`, ramps it linearly to
// zero over `ramp`, and stays off. It is latched: commands are ignored until the controller
// sends NMT start again. Pure: time is passed in.
#include <string>

#include "core/time.hpp"
#include "drivers/socketcan/stim_protocol.hpp"

namespace stance::sim::can_devices {

struct KeepAliveTimes {
  Nanos heartbeat_timeout = from_ms(300);
  Nanos command_timeout = from_ms(100);
  Nanos hold = from_seconds(5.0);
  Nanos ramp = from_seconds(3.0);
};

class StimKeepAlive {
 public:
  explicit StimKeepAlive(const KeepAliveTimes& times) : times_(times) {}

  void start(Nanos now);  // NMT start: normal, disarmed
  void stop();            // not operational: idle
  void on_controller_heartbeat(Nanos t) { last_heartbeat_ = t; }
  // A command arrived; false when the keep-alive has tripped and the command must be ignored.
  bool on_command(Nanos t);

  // Advances the mode to `now`.
  can::stim::StimMode update(Nanos now);
  can::stim::StimMode mode() const { return mode_; }
  // The share of the held baseline to deliver at `now`: 1 while holding, falling linearly to
  // 0 over the ramp, 0 when off.
  double hold_fraction(Nanos now) const;
  const std::string& trip_reason() const { return trip_reason_; }
  Nanos tripped_at() const { return tripped_at_; }

  KeepAliveTimes& times() { return times_; }
  const KeepAliveTimes& times() const { return times_; }

 private:
  KeepAliveTimes times_;
  can::stim::StimMode mode_ = can::stim::StimMode::idle;
  bool armed_ = false;
  Nanos last_heartbeat_ = 0;
  Nanos last_command_ = 0;
  Nanos tripped_at_ = 0;
  std::string trip_reason_;
};

}  // namespace stance::sim::can_devices
