#pragma once
// The composition for a session over CAN (drivers/socketcan/): the CAN drivers behind the same
// interfaces as the simulated ones, the same ControlLoop, and per tick what a CAN network
// needs around it: SYNC at the start (the devices sample on it), the controller-state PDO and
// the stimulator's keep-alive baseline (an interlock output like every command) after it.
//
// Time is the bus's clock. Two ways to run:
// - paced (stance run --drivers can): bring-up ends with one SYNC answered by every sensor
//   (bounded); then ticks at multiples of the control period on the bus clock
//   (CLOCK_MONOTONIC, slowed by --can-time-scale on an emulated rig), sleeping in between;
//   after SYNC the tick waits (bounded) for the sensor sample it asked for.
// - lock-step (tests over the in-process bus): `lockstep(t)` is called with each tick's time,
//   before the tick (the devices answer SYNC) and after it (they act on the commands), so the
//   devices advance the simulated subject exactly as SimSession does.
#include <functional>
#include <memory>
#include <string>

#include "app/control_loop.hpp"
#include "app/session.hpp"
#include "app/tick_timing.hpp"
#include "config/profile.hpp"
#include "drivers/socketcan/can_driver_set.hpp"
#include "drivers/socketcan/can_master.hpp"
#include "safety/interlock.hpp"

namespace stance::app {

struct CanSessionOptions {
  std::function<void(Nanos)> lockstep;  // set: lock-step against in-process devices
  Nanos sample_wait = from_ms(4);       // paced: the longest a tick waits for its sample
  // paced: bring-up sends one SYNC and waits this long for every sensor's first sample
  Nanos first_sample_timeout = from_seconds(1.0);
  bool log_protocol_errors = true;      // rejected frames to stderr as they happen
  // paced: each tick's measured work time feeds the loop's overrun check (loop_overrun).
  // Set under SCHED_FIFO (--rt-priority), where a tick longer than its period is the loop's
  // own doing; time-shared, the scheduler's preemptions would dominate it (they are still
  // measured, in timing()).
  bool measured_overrun_check = false;
};

class CanSession final : public Session {
 public:
  // Brings every CAN device up; throws std::runtime_error naming the device and why if one
  // does not come up, or if the protocol's bus load for this profile is over 50 %.
  CanSession(const config::Profile& profile, can::CanBus& bus, const LoopOptions& loop_options,
             const CanSessionOptions& options);
  ~CanSession() override;

  const TickRecord& step(const std::optional<states::Command>& command) override;
  Nanos next_time() const override { return first_tick_ + static_cast<Nanos>(ticks_) * period_; }
  const ControlLoop& loop() const override { return *loop_; }
  bool real_drivers() const override { return true; }

  can::CanMaster& master() { return *master_; }
  can::CanDrivers& drivers() { return *drivers_; }
  // Paced only: how late each tick started on the bus clock and how long its work took.
  const TickTiming& timing() const { return timing_; }
  // Periods skipped because the session fell more than a period behind the bus clock.
  std::uint64_t skipped_ticks() const { return skipped_ticks_; }

 private:
  void publish_after_tick(const TickRecord& rec);
  void await_first_samples();

  const config::Profile& profile_;
  CanSessionOptions options_;
  std::unique_ptr<can::CanMaster> master_;
  std::unique_ptr<can::CanDrivers> drivers_;
  std::unique_ptr<ControlLoop> loop_;
  safety::Interlock baseline_interlock_;
  Nanos period_ = 0;
  Nanos first_tick_ = 0;
  std::uint64_t ticks_ = 0;
  TickTiming timing_;
  std::uint64_t skipped_ticks_ = 0;
  Nanos last_ramp_start_ = -1;
  can::BusState reported_bus_state_ = can::BusState::ok;
  std::uint8_t ramp_counter_ = 0;
};

// `stance run --drivers can`: a paced CanSession on a SocketCAN interface it opens and owns.
class SocketCanSession final : public Session {
 public:
  // Throws std::runtime_error with the reason (no SocketCAN, no such interface, a device
  // missing...). `time_scale`: SocketCanOptions::time_scale (1 on hardware);
  // `measured_overrun_check`: CanSessionOptions::measured_overrun_check.
  SocketCanSession(const config::Profile& profile, const std::string& interface,
                   const LoopOptions& loop_options, double time_scale = 1.0,
                   bool measured_overrun_check = false);
  ~SocketCanSession() override;
  const TickRecord& step(const std::optional<states::Command>& command) override {
    return session_->step(command);
  }
  Nanos next_time() const override { return session_->next_time(); }
  const ControlLoop& loop() const override { return session_->loop(); }
  bool real_drivers() const override { return true; }
  CanSession& can() { return *session_; }

 private:
  std::unique_ptr<can::CanBus> bus_;
  std::unique_ptr<CanSession> session_;
};

}  // namespace stance::app
