#pragma once
// The sensor node over CAN (sensor_protocol.hpp) and the three drivers that read it: force
// plates, walker handles, joint sensors. The node is shared: the first of the three to
// activate starts it (NMT start), the last to deactivate stops it. Each driver returns the
// latest complete sample of its group (stamped with the receive time of its last frame; an
// unchanged sequence means no new sample) and error, with the reason, when the node cannot be
// trusted (heartbeat lost, bus-off).
#include <string>
#include <string_view>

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

  // Where the node's three latest samples stand: a SYNC has been answered once all three
  // have moved on from a mark taken before it.
  struct SampleMark {
    std::uint32_t plates = 0, walker = 0, joints = 0;
  };
  SampleMark mark() const;
  // Every group has a newer sample than `m` (no allocation: polled while waiting).
  bool answered_since(const SampleMark& m) const;
  // The groups with no newer sample than `m`, named (" force plates walker joint angles");
  // empty once all three have one.
  std::string missing_since(const SampleMark& m) const;
  // Waits (bounded, on the bus clock) for a newer sample of every group than `m`; returns
  // missing_since(m). Bring-up and every paced tick wait through this.
  std::string await_samples_after(const SampleMark& m, Nanos timeout);

 private:
  CanMaster& master_;
  NodeLink link_;
  sensor::SampleAssembler assembler_;
  int users_ = 0;
};

// One driver per sample group of the node; Group names the driver interface, its sample type,
// its device name and where the assembler keeps its latest sample.
template <class Group>
class CanSensorDriver final : public Group::Interface {
 public:
  explicit CanSensorDriver(CanSensorNode& node) : node_(node) {}
  std::string_view device_name() const override { return Group::kName; }

 protected:
  drivers::IoResult on_configure() override {
    std::string error;
    return checked(node_.configure(error), error);
  }
  drivers::IoResult on_activate() override {
    std::string error;
    return checked(node_.acquire(error), error);
  }
  drivers::IoResult on_deactivate() override {
    node_.release();
    return drivers::IoResult::ok;
  }
  drivers::IoResult do_read(typename Group::Sample& sample) override {
    node_.service();
    sample = Group::latest(node_.samples());
    const std::string why = node_.problem();
    return checked(why.empty(), why);
  }

 private:
  drivers::IoResult checked(bool ok, const std::string& error) {
    if (ok) return drivers::IoResult::ok;
    this->set_error(std::string(Group::kName) + ": " + error);
    return drivers::IoResult::error;
  }

  CanSensorNode& node_;
};

struct ForcePlateGroup {
  using Interface = drivers::ForcePlates;
  using Sample = ForcePlateSample;
  static constexpr std::string_view kName = "can_force_plates";
  static const Sample& latest(const sensor::SampleAssembler& a) { return a.plates(); }
};
struct WalkerGroup {
  using Interface = drivers::WalkerHandles;
  using Sample = WalkerSample;
  static constexpr std::string_view kName = "can_walker_handles";
  static const Sample& latest(const sensor::SampleAssembler& a) { return a.walker(); }
};
struct JointGroup {
  using Interface = drivers::JointSensors;
  using Sample = JointSample;
  static constexpr std::string_view kName = "can_joint_sensors";
  static const Sample& latest(const sensor::SampleAssembler& a) { return a.joints(); }
};

using CanForcePlates = CanSensorDriver<ForcePlateGroup>;
using CanWalkerHandles = CanSensorDriver<WalkerGroup>;
using CanJointSensors = CanSensorDriver<JointGroup>;

}  // namespace stance::can
