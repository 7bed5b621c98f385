#pragma once
// CiA 402 (IEC 61800-7-201) drive profile, as far as the perturbation actuators need it: the
// power state machine (statusword -> state, controlword commands and the drive's transitions),
// profile torque mode (0x6060 = 4) with target torque 0x6071 and torque slope 0x6087, and the
// PDO mapping stance configures on the drives (docs/can_protocol.md):
//   RPDO1 0x200 + node: controlword (u16) | target torque (i16, per mille of rated)
//   TPDO1 0x180 + node: statusword (u16) | torque actual value (i16, per mille), on SYNC
// Seed 001's actuators are linear (Copley STA2506 servotubes): their "torque" is a force and
// the rated torque 0x6076 is the rated force in mN.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "core/pull.hpp"
#include "drivers/socketcan/canopen.hpp"

namespace stance::can::cia402 {

namespace obj {
constexpr std::uint16_t controlword = 0x6040;
constexpr std::uint16_t statusword = 0x6041;
constexpr std::uint16_t quick_stop_option = 0x605A;
constexpr std::uint16_t modes_of_operation = 0x6060;
constexpr std::uint16_t modes_display = 0x6061;
constexpr std::uint16_t target_torque = 0x6071;
constexpr std::uint16_t max_torque = 0x6072;
constexpr std::uint16_t rated_torque = 0x6076;
constexpr std::uint16_t torque_actual = 0x6077;
constexpr std::uint16_t torque_slope = 0x6087;
}  // namespace obj
constexpr std::int8_t kProfileTorqueMode = 4;

enum class PowerState : std::uint8_t {
  not_ready_to_switch_on,
  switch_on_disabled,
  ready_to_switch_on,
  switched_on,
  operation_enabled,
  quick_stop_active,
  fault_reaction_active,
  fault,
};
std::string_view to_string(PowerState s);

// CiA 402 statusword bit patterns (bits 0-3, 5, 6). Nothing for a word matching no state.
std::optional<PowerState> decode_statusword(std::uint16_t sw);
// The statusword a drive in `s` reports (voltage-enabled and remote bits as a drive on the bus
// under CANopen control sets them).
std::uint16_t encode_statusword(PowerState s);
constexpr std::uint16_t kStatusTargetReached = 0x0400;

namespace controlword {
constexpr std::uint16_t disable_voltage = 0x0000;
constexpr std::uint16_t quick_stop = 0x0002;
constexpr std::uint16_t shutdown = 0x0006;
constexpr std::uint16_t switch_on = 0x0007;  // also "disable operation" from enabled
constexpr std::uint16_t enable_operation = 0x000F;
constexpr std::uint16_t fault_reset = 0x0080;  // acts on the 0 -> 1 edge of bit 7
}  // namespace controlword

enum class DriveCommand : std::uint8_t {
  none,
  shutdown,
  switch_on,
  enable_operation,
  disable_voltage,
  quick_stop,
  fault_reset,
};
std::string_view to_string(DriveCommand c);
// The command a controlword carries; fault_reset only on the rising edge of bit 7.
DriveCommand decode_controlword(std::uint16_t cw, std::uint16_t previous_cw);

// The drive's side of the state machine (CiA 402 transitions 2-16), with a fault present
// forcing fault reaction -> fault, and quick stop held (option code 6) until disable voltage.
PowerState next_state(PowerState s, DriveCommand c, bool fault_present);

// The controller's side: the controlword that moves a drive in `s` one step towards
// operation enabled; nothing when it is there or must be waited for.
std::optional<std::uint16_t> controlword_towards_enabled(PowerState s);

struct DriveCommandPdo {
  std::uint16_t controlword = 0;
  std::int16_t target_torque = 0;  // per mille of rated
};
struct DriveStatusPdo {
  std::uint16_t statusword = 0;
  PowerState state = PowerState::not_ready_to_switch_on;
  std::int16_t torque_actual = 0;  // per mille of rated
};
CanFrame encode_command_pdo(canopen::NodeId node, const DriveCommandPdo& p);
Decoded<DriveCommandPdo> decode_command_pdo(const CanFrame& f, canopen::NodeId node);
CanFrame encode_status_pdo(canopen::NodeId node, std::uint16_t statusword, std::int16_t torque);
Decoded<DriveStatusPdo> decode_status_pdo(const CanFrame& f, canopen::NodeId node);

// A trapezoid pull (seed 001 §2.6.2) in profile torque mode: the drive ramps to the target at
// the torque slope, so the controller sets slope = peak / rise, target = peak at onset, and
// (slope = peak / fall) target = 0 at onset + rise + dwell.
struct TorquePullPlan {
  std::int16_t peak_permille = 0;
  std::uint32_t rise_slope = 0;  // per mille per second
  std::uint32_t fall_slope = 0;
  Nanos release_after = 0;       // rise + dwell: when the target goes back to 0
  Nanos total = 0;               // rise + dwell + fall
};
// Empty, with the reason in `error`, when the pull cannot be played: not finite or negative,
// too small to be one per mille, over `max_permille`, or a phase <= 0.
std::optional<TorquePullPlan> plan_torque_pull(const PullProfile& pull, double rated_force_n,
                                               std::int16_t max_permille, std::string& error);

}  // namespace stance::can::cia402
