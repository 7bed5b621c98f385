#pragma once
// A simulated sensor node (sensor_protocol.hpp): at every SYNC, in operational, one sample of
// the subject's force plates, walker handles and joints as the 12 multiplexed TPDO1 frames.
// A subject whose physics engine failed (Subject::engine_fault(), rung 2) has no readings to
// trust: the node then sends no samples, as an amplifier that lost its transducers, and the
// controller sees its sensors go stale, as the in-process simulated drivers make it see.
#include "drivers/socketcan/network_layout.hpp"
#include "sim/can_devices/sim_node.hpp"
#include "sim/world.hpp"

namespace stance::sim::can_devices {

class SimSensorNode final : public SimNode {
 public:
  SimSensorNode(can::CanEndpoint& endpoint, const can::NetworkLayout& layout, Subject& world);
  void on_sync(Nanos now);
  std::uint64_t samples_sent() const { return samples_; }
  // Off: the node answers NMT and keeps its heartbeat but sends no samples (a sensor
  // amplifier that failed behind a live CAN interface).
  void set_sampling(bool on) { sampling_ = on; }

 private:
  can::NetworkLayout layout_;
  Subject& world_;
  int sequence_ = 0;
  std::uint64_t samples_ = 0;
  bool sampling_ = true;
};

// A simulated e-stop button box (estop_protocol.hpp): heartbeat, and its state on every change
// and every estop_period while operational.
class SimEstopNode final : public SimNode {
 public:
  SimEstopNode(can::CanEndpoint& endpoint, const can::NetworkLayout& layout);
  void press(Nanos now) { set_pressed(true, now); }
  void release(Nanos now) { set_pressed(false, now); }
  bool pressed() const { return pressed_; }

 protected:
  void on_state_change(NmtState from, NmtState to, Nanos now) override;
  void on_service(Nanos now) override;

 private:
  void set_pressed(bool p, Nanos now);
  void send_state(Nanos now);

  can::NetworkLayout layout_;
  bool pressed_ = false;
  std::uint8_t counter_ = 0;
  Nanos last_sent_ = 0;
  bool sent_ = false;
};

}  // namespace stance::sim::can_devices
