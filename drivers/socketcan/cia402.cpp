#include "drivers/socketcan/cia402.hpp"

#include <cmath>

namespace stance::can::cia402 {

std::string_view to_string(PowerState s) {
  switch (s) {
    case PowerState::not_ready_to_switch_on: return "not ready to switch on";
    case PowerState::switch_on_disabled: return "switch on disabled";
    case PowerState::ready_to_switch_on: return "ready to switch on";
    case PowerState::switched_on: return "switched on";
    case PowerState::operation_enabled: return "operation enabled";
    case PowerState::quick_stop_active: return "quick stop active";
    case PowerState::fault_reaction_active: return "fault reaction active";
    case PowerState::fault: return "fault";
  }
  return "?";
}

std::string_view to_string(DriveCommand c) {
  switch (c) {
    case DriveCommand::none: return "none";
    case DriveCommand::shutdown: return "shutdown";
    case DriveCommand::switch_on: return "switch on";
    case DriveCommand::enable_operation: return "enable operation";
    case DriveCommand::disable_voltage: return "disable voltage";
    case DriveCommand::quick_stop: return "quick stop";
    case DriveCommand::fault_reset: return "fault reset";
  }
  return "?";
}

std::optional<PowerState> decode_statusword(std::uint16_t sw) {
  // CiA 402 Table 30: "x" bits are don't care.
  if ((sw & 0x4F) == 0x00) return PowerState::not_ready_to_switch_on;  // x0xx 0000
  if ((sw & 0x4F) == 0x40) return PowerState::switch_on_disabled;      // x1xx 0000
  if ((sw & 0x6F) == 0x21) return PowerState::ready_to_switch_on;      // x01x 0001
  if ((sw & 0x6F) == 0x23) return PowerState::switched_on;             // x01x 0011
  if ((sw & 0x6F) == 0x27) return PowerState::operation_enabled;       // x01x 0111
  if ((sw & 0x6F) == 0x07) return PowerState::quick_stop_active;       // x00x 0111
  if ((sw & 0x4F) == 0x0F) return PowerState::fault_reaction_active;   // x0xx 1111
  if ((sw & 0x4F) == 0x08) return PowerState::fault;                   // x0xx 1000
  return std::nullopt;
}

std::uint16_t encode_statusword(PowerState s) {
  constexpr std::uint16_t remote = 0x0200;  // bit 9: controlled over the network
  constexpr std::uint16_t voltage = 0x0010;  // bit 4: high voltage applied
  switch (s) {
    case PowerState::not_ready_to_switch_on: return 0x0000;
    case PowerState::switch_on_disabled: return remote | 0x0040;
    case PowerState::ready_to_switch_on: return remote | voltage | 0x0021;
    case PowerState::switched_on: return remote | voltage | 0x0023;
    case PowerState::operation_enabled: return remote | voltage | 0x0027;
    case PowerState::quick_stop_active: return remote | voltage | 0x0007;
    case PowerState::fault_reaction_active: return remote | 0x000F;
    case PowerState::fault: return remote | 0x0008;
  }
  return 0;
}

DriveCommand decode_controlword(std::uint16_t cw, std::uint16_t previous_cw) {
  if ((cw & 0x80) != 0) {
    return (previous_cw & 0x80) == 0 ? DriveCommand::fault_reset : DriveCommand::none;
  }
  // CiA 402 Table 28 (bits 7, 3, 2, 1, 0).
  if ((cw & 0x02) == 0) return DriveCommand::disable_voltage;  // 0 xx0x
  if ((cw & 0x06) == 0x02) return DriveCommand::quick_stop;    // 0 x01x
  if ((cw & 0x07) == 0x06) return DriveCommand::shutdown;      // 0 x110
  if ((cw & 0x0F) == 0x07) return DriveCommand::switch_on;     // 0 0111
  if ((cw & 0x0F) == 0x0F) return DriveCommand::enable_operation;  // 0 1111
  return DriveCommand::none;
}

PowerState next_state(PowerState s, DriveCommand c, bool fault_present) {
  using P = PowerState;
  if (fault_present) {  // 13, 14; a fault reset is refused while the fault is present
    return (s == P::fault || s == P::fault_reaction_active) ? P::fault : P::fault_reaction_active;
  }
  switch (s) {
    case P::not_ready_to_switch_on: return P::switch_on_disabled;  // 1: self-test done
    case P::switch_on_disabled:
      return c == DriveCommand::shutdown ? P::ready_to_switch_on : s;  // 2
    case P::ready_to_switch_on:
      if (c == DriveCommand::switch_on) return P::switched_on;  // 3
      if (c == DriveCommand::enable_operation) return P::operation_enabled;  // 3 + 4
      if (c == DriveCommand::disable_voltage || c == DriveCommand::quick_stop) {
        return P::switch_on_disabled;  // 7
      }
      return s;
    case P::switched_on:
      if (c == DriveCommand::enable_operation) return P::operation_enabled;  // 4
      if (c == DriveCommand::shutdown) return P::ready_to_switch_on;        // 6
      if (c == DriveCommand::disable_voltage || c == DriveCommand::quick_stop) {
        return P::switch_on_disabled;  // 10
      }
      return s;
    case P::operation_enabled:
      if (c == DriveCommand::switch_on) return P::switched_on;        // 5
      if (c == DriveCommand::shutdown) return P::ready_to_switch_on;  // 8
      if (c == DriveCommand::disable_voltage) return P::switch_on_disabled;  // 9
      if (c == DriveCommand::quick_stop) return P::quick_stop_active;        // 11
      return s;
    case P::quick_stop_active:
      return c == DriveCommand::disable_voltage ? P::switch_on_disabled : s;  // 12
    case P::fault_reaction_active: return P::fault;  // 14
    case P::fault:
      return c == DriveCommand::fault_reset ? P::switch_on_disabled : s;  // 15
  }
  return s;
}

std::optional<std::uint16_t> controlword_towards_enabled(PowerState s) {
  switch (s) {
    case PowerState::switch_on_disabled: return controlword::shutdown;
    case PowerState::ready_to_switch_on: return controlword::switch_on;
    case PowerState::switched_on: return controlword::enable_operation;
    case PowerState::quick_stop_active: return controlword::disable_voltage;
    case PowerState::fault: return controlword::fault_reset;
    case PowerState::operation_enabled:
    case PowerState::not_ready_to_switch_on:
    case PowerState::fault_reaction_active: return std::nullopt;
  }
  return std::nullopt;
}

CanFrame encode_command_pdo(canopen::NodeId node, const DriveCommandPdo& p) {
  CanFrame f = classic_frame(canopen::cob::rpdo1 + node, {0, 0, 0, 0});
  put_u16(f, 0, p.controlword);
  put_i16(f, 2, p.target_torque);
  return f;
}

Decoded<DriveCommandPdo> decode_command_pdo(const CanFrame& f, canopen::NodeId node) {
  using R = Decoded<DriveCommandPdo>;
  if (f.id != canopen::cob::rpdo1 + node) return R::reject("drive RPDO1: wrong COB-ID");
  if (std::string p = canopen::classic_shape_problem(f, 4, "drive RPDO1"); !p.empty()) {
    return R::reject(p);
  }
  DriveCommandPdo p{get_u16(f, 0), get_i16(f, 2)};
  // Bits 4-6 are operation-mode specific and unused in profile torque mode; 9-15 reserved or
  // manufacturer specific, none of which stance sets.
  if ((p.controlword & 0xFE70) != 0) {
    return R::reject("drive RPDO1: controlword " + hex(p.controlword, 4) +
                     " sets bits stance never uses");
  }
  if (p.target_torque < 0) {
    return R::reject("drive RPDO1: negative target torque " + std::to_string(p.target_torque) +
                     " (a rope can only pull)");
  }
  return R::ok(p);
}

CanFrame encode_status_pdo(canopen::NodeId node, std::uint16_t statusword, std::int16_t torque) {
  CanFrame f = classic_frame(canopen::cob::tpdo1 + node, {0, 0, 0, 0});
  put_u16(f, 0, statusword);
  put_i16(f, 2, torque);
  return f;
}

Decoded<DriveStatusPdo> decode_status_pdo(const CanFrame& f, canopen::NodeId node) {
  using R = Decoded<DriveStatusPdo>;
  if (f.id != canopen::cob::tpdo1 + node) return R::reject("drive TPDO1: wrong COB-ID");
  if (std::string p = canopen::classic_shape_problem(f, 4, "drive TPDO1"); !p.empty()) {
    return R::reject(p);
  }
  DriveStatusPdo p;
  p.statusword = get_u16(f, 0);
  p.torque_actual = get_i16(f, 2);
  const std::optional<PowerState> s = decode_statusword(p.statusword);
  if (!s) {
    return R::reject("drive TPDO1: statusword " + hex(p.statusword, 4) +
                     " matches no CiA 402 state");
  }
  p.state = *s;
  return R::ok(p);
}

std::optional<TorquePullPlan> plan_torque_pull(const PullProfile& pull, double rated_force_n,
                                               std::int16_t max_permille, std::string& error) {
  if (!std::isfinite(pull.peak_n) || pull.peak_n < 0.0) {
    error = "pull peak must be a finite force >= 0 N";
    return std::nullopt;
  }
  if (!(rated_force_n > 0.0)) {
    error = "drive rated force must be positive";
    return std::nullopt;
  }
  if (pull.shape.rise <= 0 || pull.shape.dwell <= 0 || pull.shape.fall <= 0) {
    error = "pull rise, dwell and fall must all be > 0";
    return std::nullopt;
  }
  const double permille = std::round(pull.peak_n / rated_force_n * 1000.0);
  if (permille < 1.0) {
    error = "pull of " + std::to_string(pull.peak_n) + " N is below 1 per mille of the rated " +
            std::to_string(rated_force_n) + " N";
    return std::nullopt;
  }
  if (permille > max_permille) {
    error = "pull of " + std::to_string(pull.peak_n) + " N is over the drive's maximum of " +
            std::to_string(max_permille) + " per mille of " + std::to_string(rated_force_n) + " N";
    return std::nullopt;
  }
  TorquePullPlan p;
  p.peak_permille = static_cast<std::int16_t>(permille);
  p.rise_slope = static_cast<std::uint32_t>(std::llround(permille / to_seconds(pull.shape.rise)));
  p.fall_slope = static_cast<std::uint32_t>(std::llround(permille / to_seconds(pull.shape.fall)));
  p.release_after = pull.shape.rise + pull.shape.dwell;
  p.total = pull.shape.total();
  return p;
}

}  // namespace stance::can::cia402
