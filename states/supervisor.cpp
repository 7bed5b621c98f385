// The supervisor's tick: ramps, faults and the events of design.md's "The supervisor".
// The operator's command matrix is in command_table.cpp.
#include "states/supervisor.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>

#include "states/tick.hpp"

namespace stance::states {

namespace detail {

std::string fixed(double v, int decimals) {
  char buf[48];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, decimals);
  return ec == std::errc{} ? std::string(buf, end) : std::string("?");
}

bool heading_to_zero(const Decision& d) {
  return std::all_of(d.baseline_to_us.begin(), d.baseline_to_us.end(),
                     [](double pw) { return pw == 0.0; });
}

void emit(Tick& t, Event::Kind kind, State from, State to, const Reason& why) {
  t.events.push_back(Event{kind, t.now, from, to, why, t.command_text});
}

void transition(Tick& t, State to, Reason why, Event::Kind kind) {
  Decision& d = t.d;
  const State from = d.state;
  if (from != to) {
    // Exit: leaving fault (only by ack) ends the latched action and the feedback freeze.
    if (from == State::fault) {
      d.action = safety::FaultAction::none;
      d.feedback_frozen = false;
    }
    // Entry: every state starts its detectors and timers afresh.
    d.state = to;
    d.since = t.now;
    d.cop_over_since = -1;
    d.walker_over_since = -1;
    d.quiet_since = -1;
    if (to != State::perturbed && to != State::recovery) {
      d.disturbance_since = -1;
      d.peak_cop_error_mm = 0.0;
    }
  }
  d.why = why;
  emit(t, kind, from, to, why);
}

void refuse(Tick& t, ReasonCode code, std::string text) {
  emit(t, Event::Kind::refused, t.d.state, t.d.state, Reason{code, std::move(text)});
}

namespace {
void begin_ramp(Tick& t, RampKind kind, Nanos duration, Vec2 target_to) {
  Decision& d = t.d;
  // The ramp starts from the values applied now, so a ramp interrupted by another never
  // steps the stimulation.
  const double a = d.ramp_alpha(t.now);
  if (a >= 1.0) {
    d.baseline_from_us = d.baseline_to_us;
  } else {
    for (std::size_t i = 0; i < d.baseline_from_us.size(); ++i) {
      d.baseline_from_us[i] += a * (d.baseline_to_us[i] - d.baseline_from_us[i]);
    }
  }
  d.target_from_mm = d.target_at(t.now);
  d.target_to_mm = target_to;
  d.ramp = true;
  d.ramp_kind = kind;
  d.ramp_start = t.now;
  d.ramp_duration = duration;
  // The detectors' reference moves during a ramp: they re-arm when it finishes.
  d.cop_over_since = -1;
  d.walker_over_since = -1;
}
}  // namespace

void start_ramp(Tick& t, RampKind kind, Nanos duration, const std::vector<double>& baseline_to,
                Vec2 target_to) {
  begin_ramp(t, kind, duration, target_to);
  t.d.baseline_to_us = baseline_to;
}

void start_ramp_to_zero(Tick& t, RampKind kind, Nanos duration) {
  begin_ramp(t, kind, duration, t.d.target_at(t.now));
  std::fill(t.d.baseline_to_us.begin(), t.d.baseline_to_us.end(), 0.0);
}

void latch_fault(Tick& t, safety::FaultAction action, Reason why) {
  using safety::FaultAction;
  Decision& d = t.d;
  const bool in_fault = d.state == State::fault;
  const FaultAction latched = in_fault ? std::max(d.action, action) : action;
  switch (latched) {
    case FaultAction::hold_baseline:
      // Standing: the baseline already is, or is ramping to, the current posture's
      // open-loop baseline; it continues there (no step). Sitting down: it continues to
      // zero, because standing a seated subject up is never a fault reaction.
      break;
    case FaultAction::controlled_sit:
      // A ramp already heading to zero is kept: restarting it would only lengthen it.
      if (!heading_to_zero(d)) start_ramp_to_zero(t, RampKind::controlled_sit, t.cfg.stand_to_sit);
      break;
    case FaultAction::stim_off:
      std::fill(d.baseline_from_us.begin(), d.baseline_from_us.end(), 0.0);
      std::fill(d.baseline_to_us.begin(), d.baseline_to_us.end(), 0.0);
      d.ramp = false;
      d.ramp_kind = RampKind::none;
      break;
    case FaultAction::none:
    case FaultAction::warn:
      return;  // not latching: never a fault
  }
  d.action = latched;
  d.warn_absent_since = -1;
  d.feedback_frozen = true;
  transition(t, State::fault, std::move(why), Event::Kind::fault_raised);
}

}  // namespace detail

namespace {

using detail::Tick;
using detail::fixed;

void finish_ramp(Tick& t) {
  Decision& d = t.d;
  if (!d.ramp || t.now - d.ramp_start < d.ramp_duration) return;
  const RampKind kind = d.ramp_kind;
  d.ramp = false;
  d.ramp_kind = RampKind::none;
  d.baseline_from_us = d.baseline_to_us;
  d.target_from_mm = d.target_to_mm;
  detail::emit(t, Event::Kind::info, d.state, d.state,
               Reason{ReasonCode::ramp_finished, std::string(to_string(kind)) + " ramp finished"});
}

void apply_fault_demand(Tick& t) {
  using safety::FaultAction;
  Decision& d = t.d;
  const FaultAction demand = t.faults.action;
  if (safety::latches(demand)) {
    // Precedence: a higher demand raises the latched action, an equal or lower one is
    // already covered by it.
    if (d.state != State::fault || demand > d.action) {
      detail::latch_fault(t, demand, Reason{ReasonCode::fault_raised, t.faults.reason});
    }
    return;
  }
  if (d.state == State::fault) return;  // the latched action stands until ack
  // warn never changes the state: it is reported when it starts, and cleared once its cause
  // has been gone for warning_clear_hold (a cause back within that is the same warning).
  if (demand == FaultAction::warn) {
    d.warn_absent_since = -1;
    if (d.action != FaultAction::warn) {
      d.action = FaultAction::warn;
      detail::emit(t, Event::Kind::warning, d.state, d.state,
                   Reason{ReasonCode::warning, t.faults.reason});
    }
  } else if (d.action == FaultAction::warn) {
    if (d.warn_absent_since < 0) d.warn_absent_since = t.now;
    if (t.now - d.warn_absent_since >= t.cfg.warning_clear_hold) {
      d.action = FaultAction::none;
      d.warn_absent_since = -1;
      detail::emit(t, Event::Kind::info, d.state, d.state,
                   Reason{ReasonCode::warning_cleared, "warning cleared"});
    }
  }
}

double cop_error_mm(const Tick& t) {
  const Vec2 target = t.d.target_at(t.now);
  return std::hypot(t.in.cop_mm.x - target.x, t.in.cop_mm.y - target.y);
}

bool cop_over(const Tick& t) {
  return t.in.cop_valid && cop_error_mm(t) > t.cfg.disturbance_cop_error_mm;
}

bool walker_over(const Tick& t) {
  return t.in.walker_change_n > t.cfg.disturbance_walker_change_n;
}

Nanos track(bool over, Nanos since, Nanos now) { return over ? (since < 0 ? now : since) : -1; }

struct Detection {
  bool found = false;
  Nanos onset = -1;
  std::string text;
};

// Seed 001 §2.6.2's pulls, or anything that moves the CoP or loads the walker like one.
Detection detect_disturbance(Tick& t) {
  Decision& d = t.d;
  const bool armed = !d.ramp;  // the references move during a ramp
  d.cop_over_since = track(armed && cop_over(t), d.cop_over_since, t.now);
  d.walker_over_since = track(armed && walker_over(t), d.walker_over_since, t.now);
  const auto held = [&](Nanos since) { return since >= 0 && t.now - since >= t.cfg.disturbance_hold; };
  const std::string hold_ms = fixed(to_seconds(t.cfg.disturbance_hold) * 1e3, 0);
  if (t.in.actuator_busy) return {true, t.now, "actuator announcing a pull"};
  if (held(d.cop_over_since)) {
    return {true, d.cop_over_since,
            "CoP error " + fixed(cop_error_mm(t), 1) + " mm over " +
                fixed(t.cfg.disturbance_cop_error_mm, 1) + " mm for " + hold_ms + " ms"};
  }
  if (held(d.walker_over_since)) {
    return {true, d.walker_over_since,
            "walker load change " + fixed(t.in.walker_change_n, 1) + " N over " +
                fixed(t.cfg.disturbance_walker_change_n, 1) + " N for " + hold_ms + " ms"};
  }
  return {};
}

void enter_perturbed(Tick& t, const Detection& found) {
  Decision& d = t.d;
  if (d.state != State::recovery) d.resume_state = d.state;
  detail::transition(t, State::perturbed, Reason{ReasonCode::disturbance_detected, found.text});
  d.disturbance_since = found.onset;
  d.peak_cop_error_mm = t.in.cop_valid ? cop_error_mm(t) : 0.0;
}

void recovery_events(Tick& t) {
  Decision& d = t.d;
  if (const Detection found = detect_disturbance(t); found.found) {
    enter_perturbed(t, found);
    return;
  }
  const bool slow = t.in.cop_valid && t.in.cop_speed_mm_s < t.cfg.settle_speed_mm_s;
  d.quiet_since = track(slow, d.quiet_since, t.now);
  if (d.quiet_since >= 0 && t.now - d.quiet_since >= t.cfg.settle_time) {
    const double error = cop_error_mm(t);
    const double tolerance = t.cfg.posture_tolerance_mm[d.posture];
    const std::string where = fixed(error, 1) + " mm from the target (tolerance " +
                              fixed(tolerance, 1) + " mm)";
    if (error > tolerance) {
      const Reason why{ReasonCode::settled_outside_tolerance, "settled outside tolerance: " + where};
      detail::emit(t, Event::Kind::warning, d.state, d.resume_state, why);
      detail::transition(t, d.resume_state, why);
    } else {
      detail::transition(t, d.resume_state, Reason{ReasonCode::settled, "settled " + where});
    }
    return;
  }
  if (t.now - d.since >= t.cfg.recovery_timeout) {
    detail::latch_fault(t, safety::FaultAction::hold_baseline,
                        Reason{ReasonCode::recovery_timeout,
                               "recovery not settled within " +
                                   fixed(to_seconds(t.cfg.recovery_timeout), 1) + " s"});
  }
}

void run_events(Tick& t) {
  Decision& d = t.d;
  switch (d.state) {
    case State::stand:
    case State::lean_target:
      if (const Detection found = detect_disturbance(t); found.found) enter_perturbed(t, found);
      break;
    case State::perturbed:
      if (t.in.cop_valid) d.peak_cop_error_mm = std::max(d.peak_cop_error_mm, cop_error_mm(t));
      if (!t.in.actuator_busy && !cop_over(t) && !walker_over(t)) {
        detail::transition(
            t, State::recovery,
            Reason{ReasonCode::disturbance_ended,
                   "disturbance ended after " + fixed(to_seconds(t.now - d.disturbance_since), 2) +
                       " s, peak CoP error " + fixed(d.peak_cop_error_mm, 1) + " mm"});
      }
      break;
    case State::recovery:
      recovery_events(t);
      break;
    case State::sit:
    case State::fault:
    case State::count:
      break;
  }
}

}  // namespace

Decision initial_decision(const SupervisorConfig& cfg, bool feedback_on) {
  Decision d;
  d.state = State::sit;
  d.why = Reason{ReasonCode::none, "initial: seated, stimulation off"};
  d.baseline_from_us.assign(cfg.muscle_count(), 0.0);
  d.baseline_to_us.assign(cfg.muscle_count(), 0.0);
  d.posture = cfg.erect_index;
  d.target_from_mm = cfg.posture_target_mm.at(cfg.erect_index);
  d.target_to_mm = d.target_from_mm;
  d.feedback_on = feedback_on;
  d.controller = cfg.initial_controller;
  return d;
}

void update_in_place(Nanos now, Decision& d, const SupervisorInputs& in,
                     const safety::FaultDemand& faults, const std::optional<Command>& cmd,
                     const SupervisorConfig& cfg, std::vector<Event>& events) {
  const bool was_closed_loop = d.closed_loop;
  d.fire_pull.reset();  // one-tick pulses
  Tick t{now, d, in, faults, cfg, events, {}};

  finish_ramp(t);
  const bool estop = cmd && cmd->kind == Command::Kind::estop;
  if (estop) detail::handle_command(t, *cmd);
  apply_fault_demand(t);
  run_events(t);
  if (cmd && !estop) detail::handle_command(t, *cmd);

  d.closed_loop = closed_loop_rule(d);
  d.reset_integrators = d.closed_loop && !was_closed_loop;
}

Update update(Nanos now, const Decision& last, const SupervisorInputs& in,
              const safety::FaultDemand& faults, const std::optional<Command>& cmd,
              const SupervisorConfig& cfg) {
  Update u{last, {}};
  update_in_place(now, u.decision, in, faults, cmd, cfg, u.events);
  return u;
}

bool closed_loop_rule(const Decision& d) {
  const bool open_loop_ramp =
      d.ramp && (d.ramp_kind == RampKind::sit_to_stand || d.ramp_kind == RampKind::stand_to_sit);
  return d.feedback_on && detail::standing_state(d.state) && !d.feedback_frozen && !open_loop_ramp;
}

control::Setpoint to_setpoint(const Decision& d, Nanos now) {
  control::Setpoint s;
  d.baseline_at(now, s.baseline_us);
  s.target_mm = d.target_at(now);
  s.closed_loop = d.closed_loop;
  s.reset_integrators = d.reset_integrators;
  return s;
}

}  // namespace stance::states
