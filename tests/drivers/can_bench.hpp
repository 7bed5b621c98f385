#pragma once
// A CAN bench for scenario tests: the controller's bus, the simulated devices (with the
// simulated subject) on another endpoint of the same bus, and ways to move time. Two
// transports stand behind it: the in-process bus with a manual clock (bench_in_process.cpp,
// the unit tests) and a real SocketCAN vcan interface with the devices in their own thread
// (bench_vcan.cpp, run in the VM). The scenario tests are written once against this.
#include <functional>
#include <memory>
#include <string>

#include "config/profile.hpp"
#include "drivers/socketcan/can_bus.hpp"
#include "drivers/socketcan/network_layout.hpp"
#include "sim/can_devices/device_simulators.hpp"
#include "sim/world.hpp"

namespace stance::can::testing {

class Bench {
 public:
  virtual ~Bench() = default;
  virtual CanBus& controller_bus() = 0;
  // Runs `f` with exclusive access to the devices and the subject.
  virtual void with_devices(const std::function<void(sim::can_devices::DeviceSimulators&)>& f) = 0;
  // Moves time on to `t` on the bus clock (the devices keep running meanwhile).
  virtual void advance_to(Nanos t) = 0;
  // Lets what is in flight arrive and be answered.
  virtual void settle() = 0;
  // An error frame as the CAN controller would report it to every socket.
  virtual void inject_error_frame(const CanFrame& f) = 0;
  // A frame from a third node (garbage, a stray device).
  virtual void send_foreign(const CanFrame& f) = 0;
  virtual Nanos now() = 0;
  virtual bool real_time() const = 0;
};

// Null, with the reason, when this transport cannot run here (no SocketCAN, no vcan0).
std::unique_ptr<Bench> make_bench(const config::Profile& profile, const NetworkLayout& layout,
                                  std::uint64_t seed, std::string& why_not);

}  // namespace stance::can::testing
