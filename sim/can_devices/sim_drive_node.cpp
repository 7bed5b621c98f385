#include "sim/can_devices/sim_drive_node.hpp"

#include <cmath>
#include <cstdio>

#include "drivers/socketcan/canopen_emcy.hpp"

namespace stance::sim::can_devices {

namespace co = can::canopen;
namespace c4 = can::cia402;
using c4::PowerState;

namespace {
constexpr double kQuickStopSlope = 10000.0;  // per mille per second (0x6085)
}  // namespace

SimDriveNode::SimDriveNode(can::CanEndpoint& endpoint, const can::NetworkLayout& layout,
                           PullDirection dir, Subject& world, const PullShape& lab_shape)
    : SimNode(endpoint, layout.actuator_for(dir), layout.heartbeat_period,
              "actuator " + std::string(to_string(dir))),
      layout_(layout),
      direction_(dir),
      world_(world),
      lab_shape_(lab_shape),
      max_torque_(static_cast<std::uint16_t>(layout.actuator_max_permille)) {
  serve_sdo();
  endpoint_.on(co::cob::rpdo1 + node(), [this](const can::CanFrame& f) {
    const can::Decoded<c4::DriveCommandPdo> p = c4::decode_command_pdo(f, node());
    if (!p) {
      reject(f, p.error);
      return;
    }
    if (!operational()) return;  // PDOs only in operational
    apply_controlword(p->controlword, f.timestamp);
    set_target(p->target_torque, f.timestamp);
  });
}

std::int16_t SimDriveNode::torque_actual() const {
  return static_cast<std::int16_t>(std::lround(actual_));
}

void SimDriveNode::apply_controlword(std::uint16_t cw, Nanos now) {
  advance(now);
  const c4::DriveCommand c = c4::decode_controlword(cw, controlword_);
  controlword_ = cw;
  power_ = c4::next_state(power_, c, fault_present_);
  if (power_ != PowerState::operation_enabled && power_ != PowerState::quick_stop_active) {
    actual_ = 0.0;  // no power stage: no force
    target_ = 0;
  }
}

void SimDriveNode::set_target(std::int16_t target, Nanos now) {
  advance(now);
  if (power_ != PowerState::operation_enabled || mode_ != c4::kProfileTorqueMode) return;
  if (target > static_cast<std::int16_t>(max_torque_)) target = static_cast<std::int16_t>(max_torque_);
  const bool rising_from_zero = target_ == 0 && target > 0;
  target_ = target;
  if (!rising_from_zero) return;
  const double rated_n = layout_.actuator_rated_force_n;
  PullProfile pull;
  pull.direction = direction_;
  pull.peak_n = target * rated_n * 1e-3;
  pull.shape = lab_shape_;
  pull.shape.rise = from_seconds(static_cast<double>(target) / static_cast<double>(slope_));
  if (pull.shape.rise <= 0) pull.shape.rise = 1;
  if (world_.start_pull(pull)) {
    ++pulls_;
  } else {
    std::fprintf(stderr, "%s: the subject is still feeling the previous pull\n", name().c_str());
  }
}

void SimDriveNode::advance(Nanos now) {
  const double dt = to_seconds(now - last_advance_);
  last_advance_ = now;
  if (dt <= 0.0) return;
  if (fault_present_ || power_ == PowerState::fault || power_ == PowerState::fault_reaction_active) {
    actual_ = 0.0;
    return;
  }
  const double goal = power_ == PowerState::quick_stop_active ? 0.0 : static_cast<double>(target_);
  const double rate = power_ == PowerState::quick_stop_active ? kQuickStopSlope : static_cast<double>(slope_);
  const double step = rate * dt;
  if (std::abs(goal - actual_) <= step) {
    actual_ = goal;
  } else {
    actual_ += goal > actual_ ? step : -step;
  }
}

void SimDriveNode::on_service(Nanos now) {
  advance(now);
  // Fault reaction completes at once (the power stage is cut).
  if (power_ == PowerState::fault_reaction_active || (fault_present_ && power_ != PowerState::fault)) {
    power_ = c4::next_state(power_, c4::DriveCommand::none, true);
    power_ = c4::next_state(power_, c4::DriveCommand::none, true);
  }
  if (power_ == PowerState::not_ready_to_switch_on) {
    power_ = c4::next_state(power_, c4::DriveCommand::none, false);  // self-test done
  }
}

void SimDriveNode::on_sync(Nanos now) {
  advance(now);
  if (!operational()) return;
  send(c4::encode_status_pdo(node(), c4::encode_statusword(power_), torque_actual()));
}

void SimDriveNode::inject_fault(std::uint16_t code, Nanos now) {
  advance(now);
  fault_present_ = true;
  actual_ = 0.0;
  target_ = 0;
  power_ = c4::next_state(power_, c4::DriveCommand::none, true);
  co::Emergency e;
  e.node = node();
  e.code = code;
  e.error_register = co::error_register::generic | co::error_register::device_profile;
  send(co::encode_emcy(e));
}

void SimDriveNode::local_quick_stop(Nanos now) {
  advance(now);
  power_ = c4::next_state(power_, c4::DriveCommand::quick_stop, fault_present_);
}

void SimDriveNode::clear_fault(Nanos now) {
  (void)now;
  if (!fault_present_) return;
  fault_present_ = false;
  co::Emergency reset;
  reset.node = node();
  send(co::encode_emcy(reset));
}

SdoAbort SimDriveNode::sdo_read(SdoAddress a, std::uint32_t& value, std::uint8_t& size) {
  using namespace co::sdo_abort;
  if (a.sub != 0) return no_sub_index;
  switch (a.index) {
    case c4::obj::controlword: value = controlword_; size = 2; return 0;
    case c4::obj::statusword: value = c4::encode_statusword(power_); size = 2; return 0;
    case c4::obj::quick_stop_option: value = static_cast<std::uint16_t>(quick_stop_option_); size = 2; return 0;
    case c4::obj::modes_of_operation:
    case c4::obj::modes_display: value = static_cast<std::uint8_t>(mode_); size = 1; return 0;
    case c4::obj::target_torque: value = static_cast<std::uint16_t>(target_); size = 2; return 0;
    case c4::obj::max_torque: value = max_torque_; size = 2; return 0;
    case c4::obj::rated_torque:
      value = static_cast<std::uint32_t>(std::lround(layout_.actuator_rated_force_n * 1000.0));
      size = 4;
      return 0;
    case c4::obj::torque_actual: value = static_cast<std::uint16_t>(torque_actual()); size = 2; return 0;
    case c4::obj::torque_slope: value = slope_; size = 4; return 0;
    default: return no_object;
  }
}

SdoAbort SimDriveNode::sdo_write(SdoAddress a, std::uint32_t value, std::uint8_t size) {
  using namespace co::sdo_abort;
  if (a.sub != 0) return no_sub_index;
  const Nanos now = endpoint_.now();
  switch (a.index) {
    case c4::obj::controlword:
      if (size != 2) return length_mismatch;
      apply_controlword(static_cast<std::uint16_t>(value), now);
      return 0;
    case c4::obj::modes_of_operation:
      if (size != 1) return length_mismatch;
      if (static_cast<std::int8_t>(value) != c4::kProfileTorqueMode) return invalid_value;
      mode_ = static_cast<std::int8_t>(value);
      return 0;
    case c4::obj::target_torque:
      if (size != 2) return length_mismatch;
      if (static_cast<std::int16_t>(value) < 0) return value_too_low;
      set_target(static_cast<std::int16_t>(value), now);
      return 0;
    case c4::obj::max_torque:
      if (size != 2) return length_mismatch;
      max_torque_ = static_cast<std::uint16_t>(value);
      return 0;
    case c4::obj::torque_slope:
      if (size != 4) return length_mismatch;
      if (value == 0) return value_too_low;
      advance(now);
      slope_ = value;
      return 0;
    case c4::obj::quick_stop_option:
      if (size != 2) return length_mismatch;
      quick_stop_option_ = static_cast<std::int16_t>(value);
      return 0;
    case c4::obj::statusword:
    case c4::obj::modes_display:
    case c4::obj::rated_torque:
    case c4::obj::torque_actual: return read_only;
    default: return no_object;
  }
}

}  // namespace stance::sim::can_devices
