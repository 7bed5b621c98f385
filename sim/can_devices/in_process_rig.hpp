#pragma once
// The whole CAN bench in one process for tests and lock-step sessions: a manual clock, an
// in-process bus with a controller endpoint and a device endpoint, the simulated subject and
// every device simulator on it. While the controller waits on its endpoint (bring-up, SDO
// transfers) the devices run; if they have nothing to say the clock moves on by the wait, so
// a timeout in the controller is reached in virtual time, never by sleeping.
#include <memory>

#include "config/profile.hpp"
#include "drivers/socketcan/in_process_bus.hpp"
#include "drivers/socketcan/network_layout.hpp"
#include "sim/can_devices/device_simulators.hpp"
#include "sim/subject.hpp"

namespace stance::sim::can_devices {

// manual: the clock is set by hand (lock-step, virtual time). monotonic: the clock is
// CLOCK_MONOTONIC from the rig's creation, for exercising a paced session in-process: the
// devices then run whenever the controller waits on the bus, and the clock never jumps.
enum class RigClock : std::uint8_t { manual, monotonic };

class InProcessRig {
 public:
  // The subject is the one sim_options.model names (sim::make_subject); throws
  // std::invalid_argument naming what that rung cannot build from the profile or options.
  InProcessRig(const config::Profile& profile, const SimOptions& sim_options,
               const can::NetworkLayout& layout, const PullShape& lab_shape = {},
               RigClock clock = RigClock::manual);
  InProcessRig(const InProcessRig&) = delete;
  InProcessRig& operator=(const InProcessRig&) = delete;

  // Lets the devices answer everything sent to them, and what their answers start, until the
  // bus is quiet (bounded: a chatty loop is a bug, reported by throwing std::logic_error).
  void settle();
  // Moves the clock to `t` (never backwards; manual clock only) and lets the devices run.
  void run_until(Nanos t);

  can::ManualClock& clock() { return clock_; }
  can::InProcessNetwork& network() { return network_; }
  can::InProcessBus& controller_bus() { return *controller_bus_; }
  can::InProcessBus& device_bus() { return *device_bus_; }
  Subject& world() { return *world_; }
  DeviceSimulators& devices() { return *devices_; }
  const can::NetworkLayout& layout() const { return layout_; }

 private:
  can::ManualClock clock_;
  RigClock clock_kind_;
  Nanos origin_ = 0;
  can::InProcessNetwork network_;
  std::unique_ptr<can::InProcessBus> controller_bus_;
  std::unique_ptr<can::InProcessBus> device_bus_;
  can::NetworkLayout layout_;
  std::unique_ptr<Subject> world_;
  std::unique_ptr<DeviceSimulators> devices_;
};

}  // namespace stance::sim::can_devices
