#pragma once
// Timed faults for stance-devsim (`--fault KIND@SECONDS[:ARG[:ARG]]`), applied to the device
// simulators when their time comes: the bus faults of issue 6 on a real bus.
//   stim-heartbeat-stop@T       the stimulator's heartbeat stops (it keeps stimulating)
//   stim-silent@T               the stimulator sends nothing at all
//   electrode-error@T:CH        EMCY 0xFF10 on channel CH, that output to 0
//   drive-fault@T:DIR[:CODE]    the drive for DIR (FO/BA/RI/LE) faults, EMCY CODE (hex, 2310)
//   drive-quick-stop@T:DIR      the drive's local quick stop (no EMCY)
//   sensor-silent@T             the sensor node sends nothing
//   estop-press@T / estop-release@T / estop-silent@T
//   garbage@T                   a burst of undocumented and malformed frames
//   error-passive@T / bus-off@T / restart@T   injected CAN_ERR_CRTL / BUSOFF / RESTARTED frames
#include <string>
#include <vector>

#include "sim/can_devices/device_simulators.hpp"

namespace stance::sim::can_devices {

struct TimedFault {
  Nanos at = 0;
  std::string kind;
  std::string arg1, arg2;
  std::string text;  // as given
};

// Throws std::invalid_argument naming the bad part of `spec`.
TimedFault parse_fault(const std::string& spec);

class FaultSchedule {
 public:
  explicit FaultSchedule(std::vector<TimedFault> faults);
  // Applies every fault due at `now`; returns what was applied, for the log.
  std::vector<std::string> apply_due(Nanos now, DeviceSimulators& devices, can::CanBus& bus);
  bool done() const { return next_ >= faults_.size(); }

 private:
  std::vector<TimedFault> faults_;
  std::size_t next_ = 0;
};

}  // namespace stance::sim::can_devices
