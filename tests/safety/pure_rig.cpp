#include "pure_rig.hpp"

#include <algorithm>

#include "control/cop_measurement.hpp"

namespace stance::safety::testing {

PureRig::PureRig(std::uint64_t seed, const config::Profile& profile)
    : profile_(profile),
      inputs_(seed),
      cfg_(states::make_supervisor_config(profile)),
      d_(states::initial_decision(cfg_, true)),
      controller_(profile),
      interlock_(profile),
      monitor_(profile, default_safety_config()),
      oracle_(profile),
      s_(profile, seed),
      floor_mode_(static_cast<FloorMode>(seed % 3)) {}

CheckContext PureRig::context() const {
  using states::State;
  const bool standing_state = d_.state == State::stand || d_.state == State::lean_target ||
                              d_.state == State::perturbed || d_.state == State::recovery;
  const bool transfer = d_.ramp && (d_.ramp_kind == states::RampKind::sit_to_stand ||
                                    d_.ramp_kind == states::RampKind::stand_to_sit);
  CheckContext c;
  c.now = now_;
  c.standing = standing_state && !transfer;
  c.seated = d_.state == State::sit && !d_.ramp;
  c.standing_stimulation =
      standing_state || (d_.state == State::fault && d_.action == FaultAction::hold_baseline);
  c.estop_input = inputs_.faults().estop_input;
  c.last_tick_duration = inputs_.faults().overrun ? from_ms(25) : from_ms(1);
  c.watchdog_fired = inputs_.faults().watchdog;
  c.watchdog_late_by = from_ms(100);
  return c;
}

const TickObservation& PureRig::tick() {
  now_ += kTick;
  r_.before = d_;
  r_.command = inputs_.command();
  inputs_.sample(s_, now_, d_.state != states::State::sit && d_.state != states::State::fault);
  s_.actuator.busy = now_ < pull_until_;
  s_.actuator.force_n = s_.actuator.busy ? 20.0 : 0.0;

  const control::CopMeasurement cop =
      control::measure_cop(s_.plates, profile_.plates, control::CopThresholds{});
  CheckContext c = context();
  if (cop.valid) c.cop_mm = Vec2{cop.cop_m.x * 1e3, cop.cop_m.y * 1e3};
  monitor_.check_inputs(s_.view(), c);
  r_.demand = monitor_.demand();

  states::SupervisorInputs in;
  in.cop_valid = cop.valid;
  in.cop_mm = c.cop_mm.value_or(Vec2{});
  in.actuator_busy = s_.actuator.busy;
  in.pre_stand_failure = monitor_.pre_stand_failure();
  in.stimulation_at_zero = std::all_of(s_.stim.channels.begin(), s_.stim.channels.end(),
                                       [](const ChannelStatus& ch) { return ch.applied_pw_us == 0; });
  std::vector<states::Event> events;
  states::update_in_place(now_, d_, in, monitor_.demand(), r_.command, cfg_, events);
  r_.after = d_;
  if (d_.fire_pull) pull_until_ = now_ + d_.fire_pull->shape.total();

  const control::Setpoint sp = states::to_setpoint(d_, now_);
  std::vector<double> request = controller_.compute(sp, cop).pw_us;
  inputs_.corrupt(request);
  r_.baseline = sp.baseline_us;
  InterlockContext ic;
  ic.now = now_;
  ic.closed_loop = d_.closed_loop;
  ic.floor_mode = floor_mode_;
  ic.baseline_us = r_.baseline;
  ic.zero_required = d_.state == states::State::sit && !d_.ramp;
  ic.stim_off = d_.state == states::State::fault && d_.action == FaultAction::stim_off;
  r_.interlock = ic;
  SafeStimCommand out = interlock_.apply(request, ic);
  OutputCheck o;
  o.now = now_;
  o.requested_pw_us = request;
  o.command = &out;
  o.clamps = interlock_.last_clamps();
  o.interlock = ic;
  r_.output_ok = monitor_.check_output(o);
  if (!r_.output_ok) out = interlock_.off(now_);
  r_.oracle = oracle_.check(out, ic);
  oracle_.note_written(out);
  monitor_.note_written(out);
  r_.written = out.channels();
  s_.apply(out);
  inputs_.after_apply(s_);
  return r_;
}

}  // namespace stance::safety::testing
