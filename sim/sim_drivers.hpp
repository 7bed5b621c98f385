#pragma once
// Simulated drivers behind the same contracts as the hardware ones (drivers/interfaces.hpp):
// each reads or writes the simulated World it was made for. The World must outlive them.
#include "drivers/interfaces.hpp"
#include "sim/subject.hpp"

namespace stance::sim {

// Stores each SafeStimCommand's per-channel PW and amplitude in the world (the muscles see
// them after the electromechanical delay); status reports what was applied, per channel in
// profile order. A command naming a channel the profile does not have is an error and
// changes nothing.
class SimStimulator final : public drivers::Stimulator {
 public:
  explicit SimStimulator(Subject& world) : world_(world) {}
  std::string_view device_name() const override { return "sim_stimulator"; }

 protected:
  drivers::IoResult do_write(const safety::SafeStimCommand& command) override;
  drivers::IoResult do_read(StimulatorStatus& status) override;

 private:
  Subject& world_;
};

class SimForcePlates final : public drivers::ForcePlates {
 public:
  explicit SimForcePlates(Subject& world) : world_(world) {}
  std::string_view device_name() const override { return "sim_force_plates"; }

 protected:
  drivers::IoResult do_read(ForcePlateSample& sample) override;

 private:
  Subject& world_;
};

class SimWalkerHandles final : public drivers::WalkerHandles {
 public:
  explicit SimWalkerHandles(Subject& world) : world_(world) {}
  std::string_view device_name() const override { return "sim_walker_handles"; }

 protected:
  drivers::IoResult do_read(WalkerSample& sample) override;

 private:
  Subject& world_;
};

// The 9 joint DOF of core/sensors.hpp from the model: trunk pitch is the HAT's pitch from
// vertical (the two-plane model lumps the lumbar joint into the hip), ankles and hips from the
// sagittal pendulum (both sides alike), hip ab/adduction from the coronal linkage, knees at
// their locked (0) angle unless they buckle.
class SimJointSensors final : public drivers::JointSensors {
 public:
  explicit SimJointSensors(Subject& world) : world_(world) {}
  std::string_view device_name() const override { return "sim_joint_sensors"; }

 protected:
  drivers::IoResult do_read(JointSample& sample) override;

 private:
  Subject& world_;
};

// play() starts a pull in the world; refused (error, with the reason) while one is playing.
class SimActuator final : public drivers::PerturbationActuator {
 public:
  explicit SimActuator(Subject& world) : world_(world) {}
  std::string_view device_name() const override { return "sim_actuator"; }

 protected:
  drivers::IoResult do_play(const PullProfile& pull) override;
  drivers::IoResult do_read(ActuatorStatus& status) override;

 private:
  Subject& world_;
};

drivers::DriverSet make_sim_drivers(Subject& world);

}  // namespace stance::sim
