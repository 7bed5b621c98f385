#include "sim/sim_drivers.hpp"

#include <memory>
#include <stdexcept>
#include <string>
#include <utility>

namespace stance::sim {

namespace {
// A simulated subject whose physics engine failed is a sensor fault: the readings stop being
// trusted and the loop's fault policy takes over (design.md "Fault policy").
std::string engine_error(const Subject& subject, std::string_view device) {
  return subject.engine_fault()
             ? std::string(device) + ": simulated subject: " + *subject.engine_fault()
             : std::string();
}
}  // namespace

drivers::IoResult SimStimulator::do_write(const safety::SafeStimCommand& command) {
  try {
    world_.apply_stimulation(command.channels());
  } catch (const std::invalid_argument& e) {
    set_error(std::string(device_name()) + ": write refused: " + e.what());
    return drivers::IoResult::error;
  }
  return drivers::IoResult::ok;
}

drivers::IoResult SimStimulator::do_read(StimulatorStatus& status) {
  world_.read_stimulator_status(status);
  return drivers::IoResult::ok;
}

drivers::IoResult SimForcePlates::do_read(ForcePlateSample& sample) {
  if (std::string e = engine_error(world_, device_name()); !e.empty()) {
    set_error(std::move(e));
    return drivers::IoResult::error;
  }
  sample = world_.plates();
  return drivers::IoResult::ok;
}

drivers::IoResult SimWalkerHandles::do_read(WalkerSample& sample) {
  if (std::string e = engine_error(world_, device_name()); !e.empty()) {
    set_error(std::move(e));
    return drivers::IoResult::error;
  }
  sample = world_.walker();
  return drivers::IoResult::ok;
}

drivers::IoResult SimJointSensors::do_read(JointSample& sample) {
  if (std::string e = engine_error(world_, device_name()); !e.empty()) {
    set_error(std::move(e));
    return drivers::IoResult::error;
  }
  sample = world_.joints();
  return drivers::IoResult::ok;
}

drivers::IoResult SimActuator::do_play(const PullProfile& pull) {
  try {
    if (!world_.start_pull(pull)) {
      set_error(std::string(device_name()) + ": play refused: a pull is already playing");
      return drivers::IoResult::error;
    }
  } catch (const std::invalid_argument& e) {
    set_error(std::string(device_name()) + ": play refused: " + e.what());
    return drivers::IoResult::error;
  }
  return drivers::IoResult::ok;
}

drivers::IoResult SimActuator::do_read(ActuatorStatus& status) {
  status = world_.actuator();
  return drivers::IoResult::ok;
}

drivers::DriverSet make_sim_drivers(Subject& world) {
  drivers::DriverSet set;
  set.stimulator = std::make_unique<SimStimulator>(world);
  set.force_plates = std::make_unique<SimForcePlates>(world);
  set.walker = std::make_unique<SimWalkerHandles>(world);
  set.joints = std::make_unique<SimJointSensors>(world);
  set.actuator = std::make_unique<SimActuator>(world);
  return set;
}

}  // namespace stance::sim
