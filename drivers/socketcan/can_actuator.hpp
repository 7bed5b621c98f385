#pragma once
// The four perturbation actuators (seed 001 §2.6.2: front, back, right and left of the
// subject) as CiA 402 drives in profile torque mode, behind one PerturbationActuator.
//
// configure(): per drive, heartbeat seen; rated force 0x6076 read; 0x6060 = 4 (profile
//   torque) written and 0x6061 read back; target torque 0x6071 = 0.
// activate(): NMT start; controlword steps (SDO 0x6040, statusword 0x6041 read back) through
//   the power state machine to operation enabled.
// play(): the drive of the pull's direction gets torque slope 0x6087 = peak / rise (SDO, when
//   it changed) and then RPDO1 {enable operation, peak}; at rise + dwell RPDO1 {enable
//   operation, 0} (after 0x6087 = peak / fall if that differs). The drive makes the ramps.
// Any fault (an EMCY, a statusword fault or a drive leaving operation enabled, a lost
// heartbeat, an SDO abort or timeout, a stale status, bus-off) quick-stops every drive
// (RPDO1 {quick stop, 0}), drops the pull, and is latched and reported (read() -> error with
// the reason, status.fault) until the actuator is deactivated and activated again.
#include <array>
#include <memory>
#include <optional>

#include "drivers/interfaces.hpp"
#include "drivers/socketcan/cia402.hpp"
#include "drivers/socketcan/node_link.hpp"
#include "drivers/socketcan/sdo_channel.hpp"

namespace stance::can {

class CanPerturbationActuator final : public drivers::PerturbationActuator {
 public:
  explicit CanPerturbationActuator(CanMaster& master);
  std::string_view device_name() const override { return "can_actuators"; }

  // Runs the pull and fault logic between reads (an SDO answer may release a target).
  void poll() { service(); }
  bool faulted() const { return !fault_.empty(); }
  const std::string& fault_reason() const { return fault_; }
  std::uint64_t quick_stops_sent() const { return quick_stops_; }

 protected:
  drivers::IoResult on_configure() override;
  drivers::IoResult on_activate() override;
  drivers::IoResult on_deactivate() override;
  drivers::IoResult do_play(const PullProfile& pull) override;
  drivers::IoResult do_read(ActuatorStatus& status) override;

 private:
  struct Drive {
    Drive(CanMaster& m, canopen::NodeId node, PullDirection d);
    PullDirection direction;
    NodeLink link;
    SdoChannel sdo;
    std::optional<cia402::DriveStatusPdo> status;
    Nanos status_at = 0;
    double rated_force_n = 0.0;
    std::uint32_t slope = 0;  // last torque slope written
  };
  struct Pull {
    PullDirection direction = PullDirection::fo;
    cia402::TorquePullPlan plan;
    bool started = false;   // the peak target has been sent
    Nanos onset = 0;
    bool released = false;  // the zero target has been sent
  };

  Drive& drive(PullDirection d) { return *drives_[static_cast<std::size_t>(d)]; }
  void service();
  void check_drive(Drive& d);
  bool send_target(Drive& d, std::int16_t permille, std::string& error);
  void latch_fault(std::string why);
  bool enable(Drive& d, std::string& error);

  CanMaster& master_;
  std::array<std::unique_ptr<Drive>, 4> drives_;
  std::optional<Pull> pull_;
  std::string fault_;
  std::uint64_t quick_stops_ = 0;
  Nanos active_since_ = 0;
};

}  // namespace stance::can
