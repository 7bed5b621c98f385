#include "loop_rig.hpp"

namespace stance::safety::testing {

LoopRig::LoopRig(std::uint64_t seed, const config::Profile& profile)
    : profile_(profile),
      inputs_(seed),
      bench_(profile, seed),
      drivers_(make_fake_drivers(bench_)),
      estop_(bench_),
      loop_(profile, drivers_, app::LoopOptions{}),
      oracle_(profile) {
  estop_.configure();
  estop_.activate();
  loop_.attach_estop_input(&estop_);
  bench_.after_write = [this](Sensors& s) { inputs_.after_apply(s); };
}

void LoopRig::stall() {
  for (int k = 0; k < 15; ++k) {
    now_ += kTick;
    bench_.now = now_;
    if (loop_.poll_watchdog(now_)) {
      ++watchdog_firings_;
      oracle_.note_written(*bench_.last_written());
    }
  }
}

const TickObservation& LoopRig::tick() {
  if (inputs_.faults().watchdog && inputs_.one_in(20)) stall();
  now_ += kTick;
  bench_.now = now_;
  r_.before = loop_.decision();
  r_.command = inputs_.command();
  const states::State s = r_.before.state;
  inputs_.sample(bench_.sensors, now_, s != states::State::sit && s != states::State::fault);
  bench_.estop_pressed = inputs_.faults().estop_input;
  loop_.note_tick_duration(inputs_.faults().overrun ? from_ms(25) : from_ms(1));

  const app::TickRecord& rec = loop_.tick(now_, r_.command);
  r_.after = loop_.decision();
  r_.demand = loop_.safety().demand();
  // The interlock's context, rebuilt from what the loop decided (to_setpoint is pure).
  r_.baseline = states::to_setpoint(r_.after, now_).baseline_us;
  InterlockContext ic;
  ic.now = now_;
  ic.closed_loop = rec.closed_loop;
  ic.baseline_us = r_.baseline;
  ic.zero_required = r_.after.state == states::State::sit && !r_.after.ramp;
  ic.stim_off = r_.after.state == states::State::fault && r_.after.action == FaultAction::stim_off;
  r_.interlock = ic;
  const std::optional<SafeStimCommand> written = bench_.last_written();
  r_.written = written ? written->channels() : std::vector<ChannelCommand>{};
  r_.oracle = written ? oracle_.check(*written, ic) : std::vector<InvariantViolation>{};
  if (written) oracle_.note_written(*written);
  r_.output_ok = !loop_.safety().flags()[FlagId::invariant_violated].raised;
  return r_;
}

}  // namespace stance::safety::testing
