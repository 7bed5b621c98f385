#include "drivers/socketcan/can_driver_set.hpp"

namespace stance::can {

drivers::IoResult CanDrivers::bring_up(std::string& error) {
  if (estop->configure() != drivers::IoResult::ok || estop->activate() != drivers::IoResult::ok) {
    error = std::string(estop->device_name()) + ": " + estop->last_error();
    return drivers::IoResult::error;
  }
  return set.bring_up(error);
}

void CanDrivers::shut_down() {
  set.shut_down();
  if (estop) estop->deactivate();
}

std::unique_ptr<CanDrivers> make_can_drivers(CanMaster& master, const config::Profile& profile) {
  auto d = std::make_unique<CanDrivers>();
  d->sensor_node = std::make_unique<CanSensorNode>(master);
  auto stim = std::make_unique<CanStimulator>(master, profile);
  auto actuator = std::make_unique<CanPerturbationActuator>(master);
  d->stimulator = stim.get();
  d->actuator = actuator.get();
  d->set.stimulator = std::move(stim);
  d->set.force_plates = std::make_unique<CanForcePlates>(*d->sensor_node);
  d->set.walker = std::make_unique<CanWalkerHandles>(*d->sensor_node);
  d->set.joints = std::make_unique<CanJointSensors>(*d->sensor_node);
  d->set.actuator = std::move(actuator);
  d->estop = std::make_unique<CanEstopInput>(master);
  return d;
}

}  // namespace stance::can
