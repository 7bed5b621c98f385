#pragma once
// Every simulated device of stance's CAN bus on one endpoint, backed by one simulated subject:
// the stimulator, the four CiA 402 actuator drives, the sensor node, the e-stop button box and
// the people in the room. At SYNC the subject is advanced to the SYNC's time and the nodes
// send their TPDOs; between SYNCs poll() keeps the subject moving with the bus clock (it does
// not stop when the controller does) and runs each node's periodic work (heartbeats, the
// stimulator's keep-alive, the drives' torque ramps, the e-stop's state).
#include <array>
#include <memory>

#include "drivers/socketcan/can_endpoint.hpp"
#include "drivers/socketcan/network_layout.hpp"
#include "sim/can_devices/room.hpp"
#include "sim/can_devices/sim_drive_node.hpp"
#include "sim/can_devices/sim_sensor_node.hpp"
#include "sim/can_devices/sim_stimulator_node.hpp"
#include "sim/world.hpp"

namespace stance::sim::can_devices {

class DeviceSimulators {
 public:
  // The world and bus must outlive this.
  DeviceSimulators(can::CanBus& bus, Subject& world, const can::NetworkLayout& layout,
                   const PullShape& lab_shape = {});
  DeviceSimulators(const DeviceSimulators&) = delete;
  DeviceSimulators& operator=(const DeviceSimulators&) = delete;

  // Every node sends its boot-up heartbeat and enters pre-operational.
  void power_on();
  // Handles every pending frame, then advances the subject to the bus clock and services the
  // nodes. Returns the number of frames handled.
  std::size_t poll();

  SimStimulatorNode& stimulator() { return *stimulator_; }
  SimDriveNode& drive(PullDirection d) { return *drives_[static_cast<std::size_t>(d)]; }
  SimSensorNode& sensors() { return *sensors_; }
  SimEstopNode& estop() { return *estop_; }
  Room& room() { return *room_; }
  can::CanEndpoint& endpoint() { return endpoint_; }
  Subject& world() { return world_; }
  const can::NetworkLayout& layout() const { return layout_; }
  std::uint64_t syncs() const { return syncs_; }
  // Every node at once: heartbeats off (the nodes keep working).
  void set_all_heartbeats(bool on);

 private:
  void on_sync(const can::CanFrame& f);
  void service(Nanos now);

  can::CanEndpoint endpoint_;
  Subject& world_;
  can::NetworkLayout layout_;
  std::unique_ptr<SimStimulatorNode> stimulator_;
  std::array<std::unique_ptr<SimDriveNode>, 4> drives_;
  std::unique_ptr<SimSensorNode> sensors_;
  std::unique_ptr<SimEstopNode> estop_;
  std::unique_ptr<Room> room_;
  std::uint64_t syncs_ = 0;
};

}  // namespace stance::sim::can_devices
