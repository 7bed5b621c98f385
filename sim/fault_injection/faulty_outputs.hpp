#pragma once
// Fault-injecting output drivers: the stimulator and the perturbation actuator.
//
// Stimulator (targets `stimulator`, `stimulator.channel.<n>`):
//   channel_failure    the channel delivers nothing (the subject's muscle gets PW 0 whatever
//                      was commanded) and reports output_error with 0 applied;
//   status_error       `stimulator`: the status says device_error; a channel: that channel
//                      reports electrode_error (it keeps stimulating: the status is what
//                      failed, which is what the checks must notice);
//   readback_mismatch  the applied PW read back differs from the command by magnitude µs
//                      (default 20) on the channel, or on every channel;
//   link_lost          `stimulator`: the status says the link is lost (as the CAN driver does
//                      on bus-off or a lost heartbeat); commands still reach the subject, as
//                      when only the stimulator's answers are lost.
// Actuator (target `actuator`):
//   fault              status.fault is set and play() is refused;
//   stuck_pulling      from the onset the actuator pulls `magnitude` N towards `direction`
//                      (default FO) and does not let go until the fault ends; a commanded pull
//                      playing at the onset finishes first.
#include <memory>
#include <optional>
#include <vector>

#include "drivers/interfaces.hpp"
#include "sim/fault_injection/decorator.hpp"
#include "sim/fault_injection/sensor_faults.hpp"
#include "sim/world.hpp"

namespace stance::sim::faults {

class FaultyStimulator final : public Decorated<drivers::Stimulator> {
 public:
  // `world` receives the failed channels' zero output; only stimulator faults are used.
  FaultyStimulator(std::unique_ptr<drivers::Stimulator> inner, Subject& world,
                   const std::vector<ScheduledFault>& faults);

  // The last command the stimulator was given (the interlock's output), for the scenario
  // runner's invariant checks; empty before the first write.
  const std::optional<safety::SafeStimCommand>& last_command() const { return last_command_; }

 protected:
  drivers::IoResult do_write(const safety::SafeStimCommand& command) override;
  drivers::IoResult do_read(StimulatorStatus& status) override;

 private:
  bool hits(const FaultSpec& spec, int channel) const {
    return !spec.target.channel || *spec.target.channel == channel;
  }

  Subject& world_;
  std::vector<FaultSpec> faults_;
  std::optional<safety::SafeStimCommand> last_command_;
};

class FaultyActuator final : public Decorated<drivers::PerturbationActuator> {
 public:
  FaultyActuator(std::unique_ptr<drivers::PerturbationActuator> inner, const Subject& world,
                 const std::vector<ScheduledFault>& faults);

 protected:
  drivers::IoResult do_play(const PullProfile& pull) override;
  drivers::IoResult do_read(ActuatorStatus& status) override;

 private:
  void engage_stuck_pulls(Nanos now);

  struct StuckPull {
    FaultSpec spec;
    bool engaged = false;
  };
  const Subject& world_;
  std::vector<FaultSpec> faults_;  // `fault` mode
  std::vector<StuckPull> stuck_;
};

}  // namespace stance::sim::faults
