#include "app/can_session.hpp"

#include <algorithm>
#include <cstdio>
#include <stdexcept>
#include <thread>

#include "app/sim_session.hpp"
#include "drivers/socketcan/bus_load.hpp"
#include "drivers/socketcan/socketcan_bus.hpp"
#include "states/supervisor.hpp"

namespace stance::app {

CanSession::CanSession(const config::Profile& profile, can::CanBus& bus,
                       const LoopOptions& loop_options, const CanSessionOptions& options)
    : profile_(profile),
      options_(options),
      baseline_interlock_(profile),
      period_(control_period(profile.control.rate_hz)) {
  timing_.period = period_;
  const can::NetworkLayout layout = can::layout_for(profile);
  if (std::string p = can::bus_load_problem(layout, profile.control.rate_hz); !p.empty()) {
    throw std::runtime_error(p);
  }
  master_ = std::make_unique<can::CanMaster>(bus, layout);
  if (options_.log_protocol_errors) {
    master_->endpoint().errors().set_sink(
        [](const std::string& m) { std::fprintf(stderr, "CAN: rejected %s\n", m.c_str()); });
  }
  drivers_ = can::make_can_drivers(*master_, profile);
  std::string error;
  if (drivers_->bring_up(error) != drivers::IoResult::ok) {
    throw std::runtime_error("CAN devices failed to start: " + error);
  }
  if (!options_.lockstep) await_first_samples();
  loop_ = std::make_unique<ControlLoop>(profile, drivers_->set, loop_options);
  // The first tick is the first period boundary after bring-up.
  const Nanos now = master_->now();
  first_tick_ = now <= 0 ? 0 : ((now + period_ - 1) / period_) * period_;
}

void CanSession::await_first_samples() {
  // The control loop's stale-sample checks start with its first tick: before that, one SYNC
  // must have been answered by every sensor, so a sensor node that is missing or slow to
  // start fails bring-up (naming it) instead of faulting the first tick.
  const can::CanSensorNode::SampleMark before = drivers_->sensor_node->mark();
  master_->send_sync();
  const std::string missing =
      drivers_->sensor_node->await_samples_after(before, options_.first_sample_timeout);
  if (!missing.empty()) {
    throw std::runtime_error("CAN devices failed to start: no sample within " +
                             std::to_string(options_.first_sample_timeout / 1'000'000) +
                             " ms of the first SYNC from:" + missing);
  }
}

CanSession::~CanSession() {
  if (drivers_) drivers_->shut_down();
}

const TickRecord& CanSession::step(const std::optional<states::Command>& command) {
  if (!options_.lockstep) {
    // More than a period behind the bus clock (a stalled host, or one vCPU under emulation):
    // running the missed ticks back to back would act on stale samples and starve the
    // devices of the CPU; resume at the current period instead and count what was skipped.
    const Nanos behind = master_->now() - next_time();
    if (behind > period_) {
      const auto missed = static_cast<std::uint64_t>(behind / period_);
      ticks_ += missed;
      skipped_ticks_ += missed;
    }
  }
  const Nanos now = next_time();
  ++ticks_;
  if (options_.lockstep) {
    options_.lockstep(now);
  } else {
    while (master_->now() < now) {
      master_->service();
      std::this_thread::sleep_for(std::chrono::nanoseconds(std::min<Nanos>(now - master_->now(), from_ms(1))));
    }
  }
  const Nanos started = options_.lockstep ? now : master_->now();
  const can::CanSensorNode::SampleMark before_sync = drivers_->sensor_node->mark();
  master_->send_sync();
  if (master_->bus_state() != reported_bus_state_) {
    // Error-passive and bus-off come as error frames: tell the operator when it changes.
    reported_bus_state_ = master_->bus_state();
    std::fprintf(stderr, "CAN bus: %s\n", master_->endpoint().bus().tracker().last_change().c_str());
  }
  if (options_.lockstep) {
    options_.lockstep(now);
  } else {
    // The devices sample at SYNC; wait (bounded) for this SYNC's whole answer, so that the
    // tick's plates, walker and joint samples are of the same instant. A missing one costs
    // the bound and is the stale checks' business.
    drivers_->sensor_node->await_samples_after(before_sync, options_.sample_wait);
  }
  const TickRecord& rec = loop_->tick(now, command);
  publish_after_tick(rec);
  if (options_.lockstep) {
    options_.lockstep(now);
    drivers_->actuator->poll();  // an SDO answer may release a pull's target at once
    options_.lockstep(now);
  } else {
    const Nanos took = master_->now() - started;
    timing_.add(started - now, took);
    if (options_.measured_overrun_check) loop_->note_tick_duration(took);
  }
  return rec;
}

void CanSession::publish_after_tick(const TickRecord& rec) {
  const states::Decision& d = loop_->decision();
  const Nanos now = rec.t;
  if (d.ramp && d.ramp_start != last_ramp_start_) {
    last_ramp_start_ = d.ramp_start;
    ramp_counter_ = static_cast<std::uint8_t>((ramp_counter_ + 1) & 0x0F);
  }
  can::ControllerState s;
  s.state = static_cast<std::uint8_t>(d.state);
  s.ramp = d.ramp;
  s.ramp_to_zero = d.ramp && std::all_of(d.baseline_to_us.begin(), d.baseline_to_us.end(),
                                         [](double pw) { return pw == 0.0; });
  s.feedback_on = d.feedback_on;
  s.ramp_counter = ramp_counter_;
  s.ramp_ms = static_cast<std::uint16_t>(std::clamp<Nanos>(d.ramp_duration / 1'000'000, 0, 65535));
  s.target_mm = rec.target_mm;
  master_->publish_state(s);

  // What the stimulator holds if this controller falls silent: the posture's open-loop
  // baseline, through an interlock of its own.
  const control::Setpoint sp = states::to_setpoint(d, now);
  safety::InterlockContext ctx;
  ctx.now = now;
  ctx.zero_required = d.state == states::State::sit && !d.ramp;
  ctx.stim_off = d.state == states::State::fault && d.action == safety::FaultAction::stim_off;
  const safety::SafeStimCommand baseline = baseline_interlock_.apply(sp.baseline_us, ctx);
  drivers_->stimulator->write_keepalive_baseline(baseline);
}

SocketCanSession::SocketCanSession(const config::Profile& profile, const std::string& interface,
                                   const LoopOptions& loop_options, double time_scale,
                                   bool measured_overrun_check) {
  can::SocketCanOptions o;
  o.clock_origin = can::monotonic_now();
  o.time_scale = time_scale;
  std::string error;
  std::unique_ptr<can::SocketCanBus> bus = can::SocketCanBus::open(interface, o, error);
  if (!bus) throw std::runtime_error(error);
  bus_ = std::move(bus);
  CanSessionOptions options;
  options.measured_overrun_check = measured_overrun_check;
  session_ = std::make_unique<CanSession>(profile, *bus_, loop_options, options);
}

SocketCanSession::~SocketCanSession() = default;

}  // namespace stance::app
