#include "drivers/socketcan/can_actuator.hpp"

#include <cmath>
#include <string>

namespace stance::can {

namespace {
constexpr Nanos kAliveTimeout = from_seconds(1.0);
constexpr int kEnableSteps = 8;
// A drive still pulling this long after the trapezoid should have ended has not obeyed.
constexpr Nanos kZeroGrace = from_ms(200);

std::string name_of(PullDirection d) { return "actuator " + std::string(to_string(d)); }
}  // namespace

CanPerturbationActuator::Drive::Drive(CanMaster& m, canopen::NodeId node, PullDirection d)
    : direction(d), link(m, node, name_of(d)), sdo(m, node) {}

CanPerturbationActuator::CanPerturbationActuator(CanMaster& master) : master_(master) {
  for (std::size_t i = 0; i < drives_.size(); ++i) {
    const auto dir = static_cast<PullDirection>(i);
    drives_[i] = std::make_unique<Drive>(master, master.layout().actuator_for(dir), dir);
    Drive* d = drives_[i].get();
    master_.endpoint().on(canopen::cob::tpdo1 + d->link.node(), [this, d](const CanFrame& f) {
      const Decoded<cia402::DriveStatusPdo> s = cia402::decode_status_pdo(f, d->link.node());
      if (!s) {
        master_.endpoint().reject(f, s.error);
        return;
      }
      d->status = *s;
      d->status_at = f.timestamp;
    });
  }
}

drivers::IoResult CanPerturbationActuator::on_configure() {
  std::string error;
  for (auto& dp : drives_) {
    Drive& d = *dp;
    const std::string who = d.link.what() + ": ";
    std::uint32_t rated_mn = 0, mode = 0;
    if (!d.link.await_alive(kAliveTimeout, error) ||
        !d.sdo.read(cia402::obj::rated_torque, 0, rated_mn, "read rated force", error) ||
        !d.sdo.write(cia402::obj::modes_of_operation, 0, static_cast<std::uint32_t>(cia402::kProfileTorqueMode), 1,
                     "set profile torque mode", error) ||
        !d.sdo.read(cia402::obj::modes_display, 0, mode, "read mode display", error) ||
        !d.sdo.write(cia402::obj::target_torque, 0, 0, 2, "zero target torque", error)) {
      set_error(error.rfind(d.link.what(), 0) == 0 ? error : who + error);
      return drivers::IoResult::error;
    }
    if (static_cast<std::int8_t>(mode) != cia402::kProfileTorqueMode) {
      set_error(who + "mode display " + std::to_string(static_cast<std::int8_t>(mode)) +
                " after selecting profile torque (4)");
      return drivers::IoResult::error;
    }
    if (rated_mn == 0) {
      set_error(who + "rated force 0x6076 is 0");
      return drivers::IoResult::error;
    }
    d.rated_force_n = rated_mn * 1e-3;
  }
  return drivers::IoResult::ok;
}

bool CanPerturbationActuator::enable(Drive& d, std::string& error) {
  for (int step = 0; step < kEnableSteps; ++step) {
    std::uint32_t sw = 0;
    if (!d.sdo.read(cia402::obj::statusword, 0, sw, "read statusword", error)) return false;
    const std::optional<cia402::PowerState> s = cia402::decode_statusword(static_cast<std::uint16_t>(sw));
    if (!s) {
      error = d.link.what() + ": statusword " + hex(sw, 4) + " matches no CiA 402 state";
      return false;
    }
    if (*s == cia402::PowerState::operation_enabled) return true;
    const std::optional<std::uint16_t> cw = cia402::controlword_towards_enabled(*s);
    if (!cw) {  // a transient state: give the drive a moment
      master_.await([] { return false; }, from_ms(10));
      continue;
    }
    // A fault reset acts on the rising edge of bit 7.
    if (*cw == cia402::controlword::fault_reset &&
        !d.sdo.write(cia402::obj::controlword, 0, 0, 2, "clear controlword", error)) {
      return false;
    }
    if (!d.sdo.write(cia402::obj::controlword, 0, *cw, 2, "write controlword", error)) return false;
  }
  error = d.link.what() + ": not operation enabled after " + std::to_string(kEnableSteps) +
          " controlword steps";
  return false;
}

drivers::IoResult CanPerturbationActuator::on_activate() {
  fault_.clear();
  pull_.reset();
  std::string error;
  for (auto& dp : drives_) {
    if (!dp->link.start(kAliveTimeout, error) || !enable(*dp, error)) {
      set_error(error);
      return drivers::IoResult::error;
    }
    dp->status.reset();  // only status sent once enabled counts
    dp->sdo.take_outcomes();
  }
  active_since_ = master_.now();
  return drivers::IoResult::ok;
}

drivers::IoResult CanPerturbationActuator::on_deactivate() {
  for (auto& dp : drives_) {
    master_.endpoint().send(cia402::encode_command_pdo(dp->link.node(), {cia402::controlword::shutdown, 0}));
    dp->link.stop();
  }
  pull_.reset();
  return drivers::IoResult::ok;
}

bool CanPerturbationActuator::send_target(Drive& d, std::int16_t permille, std::string& error) {
  const IoStatus s = master_.endpoint().send(
      cia402::encode_command_pdo(d.link.node(), {cia402::controlword::enable_operation, permille}));
  if (!s) error = d.link.what() + ": " + s.error;
  return s.ok;
}

void CanPerturbationActuator::latch_fault(std::string why) {
  if (!fault_.empty()) return;
  fault_ = std::move(why);
  // Quick stop on any fault: every drive, whatever it was doing.
  for (auto& dp : drives_) {
    dp->sdo.clear_queue();
    if (master_.endpoint().send(cia402::encode_command_pdo(dp->link.node(), {cia402::controlword::quick_stop, 0}))) {
      ++quick_stops_;
    }
  }
  pull_.reset();
}

void CanPerturbationActuator::check_drive(Drive& d) {
  if (std::string p = d.link.problem(); !p.empty()) return latch_fault(p);
  if (d.link.active_emergency()) return latch_fault(d.link.emergency_text());
  const Nanos t = master_.now();
  // Status PDOs follow SYNC, which starts with the first control tick after activation.
  const Nanos last = d.status ? d.status_at : active_since_;
  if (t - last > master_.layout().heartbeat_timeout) {
    return latch_fault(d.link.what() + ": no status PDO for " +
                       std::to_string((t - last) / 1'000'000) + " ms");
  }
  if (!d.status) return;
  if (d.status->state != cia402::PowerState::operation_enabled) {
    return latch_fault(d.link.what() + ": drive is " + std::string(cia402::to_string(d.status->state)) +
                       " (statusword " + hex(d.status->statusword, 4) + ")");
  }
  for (const canopen::SdoOutcome& o : d.sdo.take_outcomes()) {
    if (!o.ok) return latch_fault(d.link.what() + ": " + o.error);
    if (o.transfer.address.index != cia402::obj::torque_slope || !pull_ ||
        pull_->direction != d.direction) {
      continue;
    }
    // The slope is set: now the target may go out.
    std::string error;
    if (!pull_->started) {
      if (!send_target(d, pull_->plan.peak_permille, error)) return latch_fault(error);
      pull_->started = true;
      pull_->onset = t;
    } else if (!pull_->released) {
      if (!send_target(d, 0, error)) return latch_fault(error);
      pull_->released = true;
    }
  }
  d.sdo.pump();
}

void CanPerturbationActuator::service() {
  master_.service();
  if (!fault_.empty()) return;
  for (auto& dp : drives_) {
    check_drive(*dp);
    if (!fault_.empty()) return;
  }
  if (!pull_ || !pull_->started) return;
  Drive& d = drive(pull_->direction);
  const Nanos since = master_.now() - pull_->onset;
  std::string error;
  if (!pull_->released && since >= pull_->plan.release_after && d.sdo.idle()) {
    if (pull_->plan.fall_slope != d.slope) {
      d.slope = pull_->plan.fall_slope;
      d.sdo.enqueue({true, {cia402::obj::torque_slope, 0}, d.slope, 4, "set fall slope"});
      d.sdo.pump();
    } else {
      if (!send_target(d, 0, error)) return latch_fault(error);
      pull_->released = true;
    }
  }
  if (pull_->released && since >= pull_->plan.total) {
    const bool at_zero = d.status && d.status->torque_actual == 0;
    if (at_zero) {
      pull_.reset();
    } else if (since >= pull_->plan.total + kZeroGrace) {
      latch_fault(d.link.what() + ": still at " + std::to_string(d.status ? d.status->torque_actual : 0) +
                  " per mille " + std::to_string((since - pull_->plan.total) / 1'000'000) +
                  " ms after the pull should have ended");
    }
  }
}

drivers::IoResult CanPerturbationActuator::do_play(const PullProfile& pull) {
  service();
  if (!fault_.empty()) {
    set_error(std::string(device_name()) + ": play refused: faulted: " + fault_);
    return drivers::IoResult::error;
  }
  if (pull_) {
    set_error(std::string(device_name()) + ": play refused: a pull is already playing");
    return drivers::IoResult::error;
  }
  Drive& d = drive(pull.direction);
  std::string error;
  const std::optional<cia402::TorquePullPlan> plan =
      cia402::plan_torque_pull(pull, d.rated_force_n, master_.layout().actuator_max_permille, error);
  if (!plan) {
    set_error(std::string(device_name()) + ": play refused: " + error);
    return drivers::IoResult::error;
  }
  pull_ = Pull{pull.direction, *plan, false, 0, false};
  if (d.slope != plan->rise_slope) {
    d.slope = plan->rise_slope;
    d.sdo.enqueue({true, {cia402::obj::torque_slope, 0}, d.slope, 4, "set rise slope"});
    d.sdo.pump();  // the target follows when the drive confirms (service())
    return drivers::IoResult::ok;
  }
  if (!send_target(d, plan->peak_permille, error)) {
    latch_fault(error);
    set_error(std::string(device_name()) + ": " + error);
    return drivers::IoResult::error;
  }
  pull_->started = true;
  pull_->onset = master_.now();
  return drivers::IoResult::ok;
}

drivers::IoResult CanPerturbationActuator::do_read(ActuatorStatus& status) {
  service();
  status = ActuatorStatus{};
  status.stamp = master_.now();
  status.fault = !fault_.empty();
  if (pull_) {
    const Drive& d = drive(pull_->direction);
    status.busy = true;
    status.direction = pull_->direction;
    if (d.status) {
      status.force_n = d.status->torque_actual * d.rated_force_n * 1e-3;
      status.stamp = d.status_at;
    }
  }
  if (status.fault) {
    set_error(std::string(device_name()) + ": faulted (every drive quick-stopped): " + fault_);
    return drivers::IoResult::error;
  }
  return drivers::IoResult::ok;
}

}  // namespace stance::can
