#pragma once
// The composition of the CAN drivers for one session: the DriverSet the control loop drives,
// plus the e-stop input and the handles the CAN session needs (the stimulator's keep-alive
// baseline, fault state). One CanMaster (the controller's node) is shared by all of them.
#include <memory>
#include <string>

#include "config/profile.hpp"
#include "drivers/interfaces.hpp"
#include "drivers/socketcan/can_actuator.hpp"
#include "drivers/socketcan/can_estop.hpp"
#include "drivers/socketcan/can_sensors.hpp"
#include "drivers/socketcan/can_stimulator.hpp"

namespace stance::can {

struct CanDrivers {
  std::unique_ptr<CanSensorNode> sensor_node;  // first: the sensor drivers refer to it
  drivers::DriverSet set;
  std::unique_ptr<CanEstopInput> estop;
  CanStimulator* stimulator = nullptr;        // owned by set
  CanPerturbationActuator* actuator = nullptr;  // owned by set

  // The e-stop first (nothing may start without a working stop), then the driver set; stops at
  // the first failure and says which device and why.
  drivers::IoResult bring_up(std::string& error);
  void shut_down();
};

// The profile and master must outlive the drivers.
std::unique_ptr<CanDrivers> make_can_drivers(CanMaster& master, const config::Profile& profile);

}  // namespace stance::can
