#include "sim/can_devices/device_simulators.hpp"

#include "drivers/socketcan/canopen.hpp"

namespace stance::sim::can_devices {

DeviceSimulators::DeviceSimulators(can::CanBus& bus, Subject& world, const can::NetworkLayout& layout,
                                   const PullShape& lab_shape)
    : endpoint_(bus), world_(world), layout_(layout) {
  if (std::string p = can::layout_problem(layout); !p.empty()) throw std::invalid_argument(p);
  stimulator_ = std::make_unique<SimStimulatorNode>(endpoint_, layout, world);
  for (std::size_t i = 0; i < drives_.size(); ++i) {
    drives_[i] = std::make_unique<SimDriveNode>(endpoint_, layout, static_cast<PullDirection>(i),
                                                world, lab_shape);
  }
  sensors_ = std::make_unique<SimSensorNode>(endpoint_, layout, world);
  estop_ = std::make_unique<SimEstopNode>(endpoint_, layout);
  room_ = std::make_unique<Room>(endpoint_, layout, world);
  endpoint_.on(can::canopen::cob::sync, [this](const can::CanFrame& f) { on_sync(f); });
  // The master's own heartbeat is consumed by the stimulator; give the id a home for the rest.
}

void DeviceSimulators::power_on() {
  const Nanos now = endpoint_.now();
  stimulator_->power_on(now);
  for (auto& d : drives_) d->power_on(now);
  sensors_->power_on(now);
  estop_->power_on(now);
}

void DeviceSimulators::service(Nanos now) {
  world_.advance_to(now);
  stimulator_->service(now);
  for (auto& d : drives_) d->service(now);
  sensors_->service(now);
  estop_->service(now);
}

void DeviceSimulators::on_sync(const can::CanFrame& f) {
  const can::Decoded<can::canopen::Sync> s = can::canopen::decode_sync(f);
  if (!s) {
    endpoint_.reject(f, s.error);
    return;
  }
  ++syncs_;
  service(f.timestamp);
  sensors_->on_sync(f.timestamp);
  stimulator_->on_sync(f.timestamp);
  for (auto& d : drives_) d->on_sync(f.timestamp);
}

std::size_t DeviceSimulators::poll() {
  const std::size_t n = endpoint_.poll();
  service(endpoint_.now());
  return n;
}

void DeviceSimulators::set_all_heartbeats(bool on) {
  stimulator_->set_heartbeat_enabled(on);
  for (auto& d : drives_) d->set_heartbeat_enabled(on);
  sensors_->set_heartbeat_enabled(on);
  estop_->set_heartbeat_enabled(on);
}

}  // namespace stance::sim::can_devices
