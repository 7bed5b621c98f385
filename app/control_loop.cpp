#include "app/control_loop.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/units.hpp"
#include "safety/profile_hash.hpp"

namespace stance::app {

std::optional<StimulationMode> parse_stimulation_mode(std::string_view s) {
  if (s == "none") return StimulationMode::none;
  if (s == "baseline") return StimulationMode::baseline;
  if (s == "feedback") return StimulationMode::feedback;
  return std::nullopt;
}

ControlLoop::ControlLoop(const config::Profile& profile, drivers::DriverSet& drivers,
                         const LoopOptions& options)
    : profile_(profile),
      drivers_(drivers),
      options_(options),
      supervisor_(states::make_supervisor_config(profile)),
      controller_(profile, options.gain_scale),
      interlock_(profile),
      monitor_(profile, options.safety),
      signals_(static_cast<Nanos>(std::llround(1e9 / profile.control.rate_hz))),
      decision_(states::initial_decision(supervisor_,
                                         options.stimulation == StimulationMode::feedback)),
      zero_request_(profile.muscles.size(), 0.0),
      period_(static_cast<Nanos>(std::llround(1e9 / profile.control.rate_hz))),
      watchdog_(safety::WatchdogConfig{period_, options.safety.watchdog_margin}) {
  record_.applied_pw_us.assign(profile.muscles.size(), 0);
  // The joint controller: seed 002 §IV.A's PD + gravity with its Case VI defaults (KP = 1000
  // N m/rad, KD = 300 N m s/rad on rA_DP, lA_DP, rK_FE, lK_FE, lH_AA, rH_FE), every muscle in
  // its joint band [joint_min_us, p_max_us]. A profile that starts in joint mode must be able
  // to run it; one that starts in cop mode only loses the `controller joint` command.
  try {
    control::PdGravitySettings settings;
    for (const config::Muscle& m : profile.muscles) settings.floor_us.push_back(m.joint_floor_us());
    joint_controller_.emplace(profile, settings);
  } catch (const std::invalid_argument& e) {
    joint_unavailable_ = std::string("the joint controller cannot run this profile: ") + e.what();
    if (profile.control.mode == config::ControllerMode::joint) {
      throw std::invalid_argument(profile.source_file + ": control.mode = \"joint\": " +
                                  joint_unavailable_);
    }
  }
  if (profile.control.mode == config::ControllerMode::joint && !drivers.joints) {
    throw std::invalid_argument(profile.source_file +
                                ": control.mode = \"joint\" needs joint sensors, and this "
                                "session has no joint sensor driver");
  }
  blend_duration_ = static_cast<Nanos>(std::llround(profile.control.blend_s * 1e9));
  blend_offset_.assign(profile.muscles.size(), 0.0);
  request_.assign(profile.muscles.size(), 0.0);
  // Until the first tick the stimulator is off, so that is what a watchdog would hold.
  safety::InterlockContext off;
  off.zero_required = true;
  hold_.emplace(interlock_.hold_command(zero_request_, off, 0));
}

bool ControlLoop::poll_watchdog(Nanos now) {
  if (!watchdog_.poll(now)) return false;
  write_from_watchdog(*hold_);
  if (auto f = watchdog_.take_firing()) note_watchdog_firing(*f, *hold_);
  return true;
}

void ControlLoop::write_from_watchdog(const safety::SafeStimCommand& hold) {
  std::lock_guard lock(stimulator_mutex_);
  drivers_.stimulator->write(hold);
}

void ControlLoop::note_watchdog_firing(const safety::WatchdogFiring& firing,
                                       const safety::SafeStimCommand& written) {
  firing_ = firing;
  // What the stimulator now has: the reference for readback and for the slew limit.
  monitor_.note_written(written);
  interlock_.note_written(written);
}

safety::CheckContext ControlLoop::check_context(Nanos now, const control::CopMeasurement& cop) const {
  using states::State;
  // From last tick's Decision: the state the sensors were sampled in.
  const states::Decision& d = decision_;
  const bool standing_state = d.state == State::stand || d.state == State::lean_target ||
                              d.state == State::perturbed || d.state == State::recovery;
  const bool transfer = d.ramp && (d.ramp_kind == states::RampKind::sit_to_stand ||
                                   d.ramp_kind == states::RampKind::stand_to_sit);
  safety::CheckContext c;
  c.now = now;
  c.period = period_;
  c.last_tick_duration = last_tick_duration_;
  c.standing = standing_state && !transfer;
  c.seated = d.state == State::sit && !d.ramp;
  c.standing_stimulation =
      standing_state || (d.state == State::fault && d.action == safety::FaultAction::hold_baseline);
  if (cop.valid) c.cop_mm = Vec2{m_to_mm(cop.cop_m.x), m_to_mm(cop.cop_m.y)};
  c.profile_hash = safety::profile_hash(profile_);
  if (estop_) {
    c.estop_input = estop_state_.stop_requested();
    c.estop_detail = estop_state_.why;
  }
  if (firing_) {
    c.watchdog_fired = true;
    c.watchdog_late_by = firing_->late_by;
  }
  return c;
}

std::optional<std::string> ControlLoop::joint_sensors_problem() const {
  if (!joint_controller_) return joint_unavailable_;
  if (!drivers_.joints) return std::string("this session has no joint sensor driver");
  using safety::FlagId;
  for (const FlagId id : {FlagId::joint_sensors_stale, FlagId::joint_sensors_frozen,
                          FlagId::joint_sensors_not_finite, FlagId::joint_sensors_out_of_range}) {
    const safety::Flag& f = monitor_.flags()[id];
    if (f.raised) return std::string(safety::to_string(id)) + (f.why.empty() ? "" : ": " + f.why);
  }
  if (joints_.sequence == 0) return std::string("no joint sample received yet");
  for (std::size_t i = 0; i < kJointCount; ++i) {
    if (!std::isfinite(joints_.angle[i]) || !std::isfinite(joints_.velocity[i])) {
      return std::string("joint sample not finite");
    }
  }
  return std::nullopt;
}

std::span<const double> ControlLoop::controller_request(Nanos now, control::Setpoint& sp,
                                                        const control::CopMeasurement& cop) {
  const bool joint = decision_.controller == config::ControllerMode::joint &&
                     joint_controller_.has_value() && sp.closed_loop;
  // The CoP controller runs every tick, open loop while the joint controller drives: its
  // filter stays settled and its PIDs stay at reset, so switching back starts it from zero
  // integrators (the blend then carries the request from the joint controller's output).
  const control::StimRequest* cop_request = nullptr;
  if (joint) {
    sp.closed_loop = false;
    cop_request = &controller_.compute(sp, cop);
    sp.closed_loop = true;
  } else {
    cop_request = &controller_.compute(sp, cop);
  }
  cop_status_ = cop_request->status;
  c_ap_ = cop_request->c_ap;
  c_ml_ = cop_request->c_ml;

  std::span<const double> fresh = cop_request->pw_us;
  if (joint) {
    // The reference posture is the one measured when the joint controller takes over: the
    // switch is only accepted in quiet standing, so that posture is one the subject holds, and
    // PD about it starts with zero error (no kick). Seed 000's designed setpoint posture
    // (its eq 4 reference) comes with the ANN work of issue 14.
    if (!have_joint_reference_) {
      joint_reference_ = joints_.angle;
      have_joint_reference_ = true;
    }
    fresh = joint_controller_->compute(joint_reference_, joints_).allocation->pw_us;
    request_closed_loop_ = true;
  } else {
    have_joint_reference_ = false;
    request_closed_loop_ = cop_request->closed_loop;
  }

  // Bumpless (issue 14): when the source changes, the request starts where it was and follows
  // a target that moves linearly from the old controller's last output to the new one's live
  // output over blend_s, changing by at most kBlendStepUs per channel per tick. The blend ends
  // once blend_s has passed and the new output is within one step of the request, so its end
  // is no step either; a new output that keeps jumping by more than that (see the report of
  // issue 14 on PdGravity's output) keeps the blend, and the recording says so. A source change
  // mid-blend starts again from the request as it is.
  const config::ControllerMode source = joint ? config::ControllerMode::joint : config::ControllerMode::cop;
  if (source != source_ && tick_count_ > 0) {
    blend_offset_ = request_;  // the old output the target starts from
    blending_ = true;
    blend_from_ = source_;
    blend_start_ = now;
  }
  source_ = source;
  if (!blending_) {
    for (std::size_t i = 0; i < request_.size(); ++i) {
      request_[i] = i < fresh.size() ? fresh[i] : std::numeric_limits<double>::quiet_NaN();
    }
    return request_;
  }
  const double a = blend_duration_ > 0
                       ? std::clamp(double(now - blend_start_) / double(blend_duration_), 0.0, 1.0)
                       : 1.0;
  bool caught_up = a >= 1.0;
  for (std::size_t i = 0; i < request_.size() && caught_up; ++i) {
    caught_up = i < fresh.size() && std::fabs(fresh[i] - request_[i]) <= kBlendStepUs;
  }
  for (std::size_t i = 0; i < request_.size(); ++i) {
    const double v = i < fresh.size() ? fresh[i] : std::numeric_limits<double>::quiet_NaN();
    if (caught_up) {
      request_[i] = v;
      continue;
    }
    const double target = (1.0 - a) * blend_offset_[i] + a * v;
    // A non-finite output holds the request where it is (the interlock would hold it too).
    if (std::isfinite(target) && std::isfinite(request_[i])) {
      request_[i] += std::clamp(target - request_[i], -kBlendStepUs, kBlendStepUs);
    }
  }
  if (caught_up) blending_ = false;
  return request_;
}

void ControlLoop::read_sensors() {
  // A failed read leaves the previous sample in place; its stamp then ages, which is what the
  // staleness checks look at.
  drivers_.force_plates->read(plates_);
  drivers_.walker->read(walker_);
  drivers_.actuator->read(actuator_);
  drivers_.joints->read(joints_);
  // An e-stop input that cannot be read is an e-stop (drivers/estop_input.hpp).
  if (estop_ && estop_->read(estop_state_) != drivers::IoResult::ok) estop_state_.link_lost = true;
  // The stimulator's status is otherwise read after each write; before the first write the
  // pre-stand checks still need its channel map.
  if (tick_count_ == 0) {
    std::lock_guard lock(stimulator_mutex_);
    drivers_.stimulator->read(stim_status_);
  }
}

const TickRecord& ControlLoop::tick(Nanos now, const std::optional<states::Command>& command) {
  read_sensors();

  const control::CopMeasurement cop = control::measure_cop(plates_, profile_.plates, control::CopThresholds{});
  const Vec2 cop_mm{m_to_mm(cop.cop_m.x), m_to_mm(cop.cop_m.y)};
  const Vec3 walker_total = walker_.total();
  const bool quiet = decision_.state == states::State::stand ||
                     decision_.state == states::State::lean_target;
  const MotionSignals::Reference reference =
      decision_.ramp || decision_.state == states::State::sit ? MotionSignals::Reference::snap
      : quiet                                                  ? MotionSignals::Reference::track
                                                               : MotionSignals::Reference::hold;
  signals_.update(now, cop.valid, cop_mm, walker_total, reference);

  states::SupervisorInputs in;
  in.cop_valid = cop.valid;
  in.cop_mm = cop_mm;
  in.cop_speed_mm_s = signals_.cop_speed_mm_s();
  in.walker_change_n = signals_.walker_change_n();
  in.actuator_busy = actuator_.busy;
  in.stimulation_at_zero = std::all_of(record_.applied_pw_us.begin(), record_.applied_pw_us.end(),
                                       [](int pw) { return pw == 0; });

  // Safety checks -> flags -> policy: the demand the supervisor latches (design.md tick).
  monitor_.check_inputs(safety::SensorView{plates_, walker_, joints_, actuator_, stim_status_},
                        check_context(now, cop));
  firing_.reset();
  in.pre_stand_failure = monitor_.pre_stand_failure();
  in.joint_sensors_problem = joint_sensors_problem();
  states::Update u = states::update(now, decision_, in, monitor_.demand(), command, supervisor_);
  decision_ = std::move(u.decision);
  events_ = std::move(u.events);

  if (decision_.fire_pull) drivers_.actuator->play(*decision_.fire_pull);

  control::Setpoint sp = states::to_setpoint(decision_, now);
  const std::span<const double> request = controller_request(now, sp, cop);

  safety::InterlockContext ctx;
  ctx.now = now;
  ctx.closed_loop = request_closed_loop_;
  ctx.floor_mode = blending_                                   ? safety::FloorMode::blend
                   : source_ == config::ControllerMode::joint ? safety::FloorMode::joint
                                                               : safety::FloorMode::cop;
  ctx.baseline_us = sp.baseline_us;
  ctx.zero_required = decision_.state == states::State::sit && !decision_.ramp;
  ctx.stim_off = decision_.state == states::State::fault &&
                 decision_.action == safety::FaultAction::stim_off;
  const bool no_stimulation = options_.stimulation == StimulationMode::none;
  const std::span<const double> wish = no_stimulation ? std::span<const double>(zero_request_)
                                                      : request;
  safety::SafeStimCommand command_out = interlock_.apply(wish, ctx);
  // The independent re-check: a command that breaks an invariant is never written.
  safety::OutputCheck check;
  check.now = now;
  check.requested_pw_us = wish;
  check.controller_invalid_setpoint = source_ == config::ControllerMode::cop &&
                                      cop_status_ == control::FeedbackStatus::held_invalid_setpoint;
  check.command = &command_out;
  check.clamps = interlock_.last_clamps();
  check.interlock = ctx;
  if (!monitor_.check_output(check)) command_out = interlock_.off(now);
  {
    std::lock_guard lock(stimulator_mutex_);
    drivers_.stimulator->write(command_out);
    drivers_.stimulator->read(stim_status_);
  }
  monitor_.note_written(command_out);
  // What a watchdog holds if the next tick does not come: this posture's open-loop baseline,
  // slew-limited for the earliest moment the watchdog may write it.
  interlock_.refill_hold_command(sp.baseline_us, ctx, now + period_ + options_.safety.watchdog_margin,
                                 *hold_);
  watchdog_.kick(now);

  record_.t = now;
  record_.tick = tick_count_++;
  record_.state = decision_.state;
  record_.ramp = decision_.ramp;
  record_.action = decision_.action;
  record_.feedback_on = decision_.feedback_on;
  record_.closed_loop = request_closed_loop_;
  record_.controller = source_;
  record_.blending = blending_;
  record_.blend_from = blend_from_;
  record_.has_joint_error = have_joint_reference_;
  for (std::size_t i = 0; i < kJointCount; ++i) {
    record_.joint_error_rad[i] =
        have_joint_reference_ ? joint_reference_[i] - joints_.angle[i] : 0.0;
  }
  record_.cop_valid = cop.valid;
  // Exactly what the controller used (the filtered CoP when the seed 002 filter is on).
  record_.cop_mm = cop.valid ? controller_.feedback_cop_mm() : cop_mm;
  record_.target_mm = sp.target_mm;
  record_.c_ap = c_ap_;
  record_.c_ml = c_ml_;
  record_.clamped = command_out.clamped();
  monitor_.flags().active_list(record_.active_flags);
  record_.fz_left_n = plates_.left.wrench.fz;
  record_.fz_right_n = plates_.right.wrench.fz;
  record_.walker_n = walker_total;
  record_.pull_n = actuator_.busy ? actuator_.force_n : 0.0;
  record_.pull_dir = actuator_.busy ? std::optional<PullDirection>(actuator_.direction)
                                    : std::nullopt;
  for (std::size_t i = 0; i < record_.applied_pw_us.size(); ++i) {
    record_.applied_pw_us[i] =
        i < stim_status_.channels.size() ? stim_status_.channels[i].applied_pw_us : 0;
  }
  return record_;
}

}  // namespace stance::app
