#include "sim/can_devices/in_process_rig.hpp"

#include <stdexcept>

#include "drivers/socketcan/socketcan_bus.hpp"
#include "sim/make_subject.hpp"

namespace stance::sim::can_devices {

namespace {
constexpr int kSettleRounds = 64;
}  // namespace

InProcessRig::InProcessRig(const config::Profile& profile, const SimOptions& sim_options,
                           const can::NetworkLayout& layout, const PullShape& lab_shape,
                           RigClock clock)
    : clock_kind_(clock),
      origin_(can::monotonic_now()),
      network_(clock == RigClock::manual
                   ? clock_.function()
                   : std::function<Nanos()>([this] { return can::monotonic_now() - origin_; })),
      controller_bus_(network_.open("controller")),
      device_bus_(network_.open("devices")),
      layout_(layout),
      world_(make_subject(profile, sim_options)),
      devices_(std::make_unique<DeviceSimulators>(*device_bus_, *world_, layout, lab_shape)) {
  devices_->power_on();
  network_.set_idle_hook([this](Nanos timeout) {
    settle();
    if (clock_kind_ == RigClock::manual && controller_bus_->pending() == 0) {
      clock_.advance(timeout);
      devices_->poll();  // periodic work at the new time (heartbeats...)
    }
  });
}

void InProcessRig::settle() {
  for (int i = 0; i < kSettleRounds; ++i) {
    if (device_bus_->pending() == 0) {
      devices_->poll();  // still run periodic work once
      return;
    }
    devices_->poll();
  }
  throw std::logic_error("in-process CAN rig: devices still busy after 64 rounds");
}

void InProcessRig::run_until(Nanos t) {
  if (clock_kind_ == RigClock::manual && t > clock_.now()) clock_.set(t);
  settle();
}

}  // namespace stance::sim::can_devices
