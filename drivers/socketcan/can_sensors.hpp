#pragma once
// The sensor node over CAN (sensor_protocol.hpp) and the three drivers that read it: force
// plates, walker handles, joint sensors. The node is shared: the first of the three to
// activate starts it (NMT start), the last to deactivate stops it. Each driver returns the
// latest complete sample of its group (stamped with the receive time of its last frame; an
// unchanged sequence means no new sample) and error, with the reason, when the node cannot be
// trusted (heartbeat lost, bus-off).
#include "drivers/interfaces.hpp"
#include "drivers/socketcan/node_link.hpp"
#include "drivers/socketcan/sensor_protocol.hpp"

namespace stance::can {

class CanSensorNode {
 public:
  explicit CanSensorNode(CanMaster& master);
  CanSensorNode(const CanSensorNode&) = delete;
  CanSensorNode& operator=(const CanSensorNode&) = delete;

  bool configure(std::string& error);
  bool acquire(std::string& error);  // first user starts the node
  void release();                    // last user stops it
  void service() { master_.service(); }
  std::string problem() const { return link_.problem(); }

  const sensor::SampleAssembler& samples() const { return assembler_; }
  const NodeLink& link() const { return link_; }

 private:
  CanMaster& master_;
  NodeLink link_;
  sensor::SampleAssembler assembler_;
  int users_ = 0;
};

class CanForcePlates final : public drivers::ForcePlates {
 public:
  explicit CanForcePlates(CanSensorNode& node) : node_(node) {}
  std::string_view device_name() const override { return "can_force_plates"; }

 protected:
  drivers::IoResult on_configure() override;
  drivers::IoResult on_activate() override;
  drivers::IoResult on_deactivate() override;
  drivers::IoResult do_read(ForcePlateSample& sample) override;

 private:
  CanSensorNode& node_;
};

class CanWalkerHandles final : public drivers::WalkerHandles {
 public:
  explicit CanWalkerHandles(CanSensorNode& node) : node_(node) {}
  std::string_view device_name() const override { return "can_walker_handles"; }

 protected:
  drivers::IoResult on_configure() override;
  drivers::IoResult on_activate() override;
  drivers::IoResult on_deactivate() override;
  drivers::IoResult do_read(WalkerSample& sample) override;

 private:
  CanSensorNode& node_;
};

class CanJointSensors final : public drivers::JointSensors {
 public:
  explicit CanJointSensors(CanSensorNode& node) : node_(node) {}
  std::string_view device_name() const override { return "can_joint_sensors"; }

 protected:
  drivers::IoResult on_configure() override;
  drivers::IoResult on_activate() override;
  drivers::IoResult on_deactivate() override;
  drivers::IoResult do_read(JointSample& sample) override;

 private:
  CanSensorNode& node_;
};

}  // namespace stance::can
