#pragma once
// A simulated CiA 402 drive (one of seed 001's four linear actuators) in profile torque mode:
// the power state machine of cia402.hpp, an object dictionary (controlword, statusword, modes,
// target torque, torque slope, rated force...), RPDO1 {controlword, target torque}, TPDO1
// {statusword, torque actual} at every SYNC, and a torque that ramps to its target at the
// torque slope. An injected fault sends an EMCY, drops the torque and puts the drive in fault.
//
// The subject feels the pull through World::start_pull, which plays a whole trapezoid: when
// the target rises from zero, the drive starts the subject's pull with the rise its slope
// gives and the lab's dwell and fall (`lab_shape`, seed 001 §2.6.2 by default), which is what
// the controller commands; the drive's own torque (what it reports) follows the commands.
#include "core/pull.hpp"
#include "drivers/socketcan/cia402.hpp"
#include "drivers/socketcan/network_layout.hpp"
#include "sim/can_devices/sim_node.hpp"
#include "sim/world.hpp"

namespace stance::sim::can_devices {

class SimDriveNode final : public SimNode {
 public:
  SimDriveNode(can::CanEndpoint& endpoint, const can::NetworkLayout& layout, PullDirection dir,
               Subject& world, const PullShape& lab_shape = {});

  void on_sync(Nanos now);
  // Fault injection: the condition appears (EMCY `code`, fault reaction, fault) / goes away
  // (a fault reset is accepted again; the EMCY reset is sent).
  void inject_fault(std::uint16_t code, Nanos now);
  void clear_fault(Nanos now);
  // The drive's own quick-stop input (a local stop button): quick stop active, no EMCY.
  void local_quick_stop(Nanos now);

  can::cia402::PowerState power_state() const { return power_; }
  std::int16_t torque_actual() const;
  std::int16_t target() const { return target_; }
  PullDirection direction() const { return direction_; }
  std::uint64_t pulls_started() const { return pulls_; }

 protected:
  void on_service(Nanos now) override;
  SdoAbort sdo_read(SdoAddress a, std::uint32_t& value, std::uint8_t& size) override;
  SdoAbort sdo_write(SdoAddress a, std::uint32_t value, std::uint8_t size) override;

 private:
  void apply_controlword(std::uint16_t cw, Nanos now);
  void set_target(std::int16_t target, Nanos now);
  void advance(Nanos now);

  can::NetworkLayout layout_;
  PullDirection direction_;
  Subject& world_;
  PullShape lab_shape_;
  can::cia402::PowerState power_ = can::cia402::PowerState::not_ready_to_switch_on;
  std::uint16_t controlword_ = 0;
  std::int8_t mode_ = 0;
  std::int16_t target_ = 0;
  double actual_ = 0.0;  // per mille
  std::uint32_t slope_ = 1000;
  std::uint16_t max_torque_;
  std::int16_t quick_stop_option_ = 6;
  bool fault_present_ = false;
  Nanos last_advance_ = 0;
  std::uint64_t pulls_ = 0;
};

}  // namespace stance::sim::can_devices
