#pragma once
// Fault-injecting sensor drivers. Each reads its inner (simulated) driver, then lets its
// faults decide what the reader gets: SampleGate for whole samples (off, delay, drop),
// ValueFaults for the numbers (stuck, noise, drift, offset, nan, out_of_range).
//
// When no sample gets through, read() returns error and leaves the caller's sample as it was
// (its stamp then ages, which is what a staleness check sees). The two force plates are
// separate sensors: when only one plate is silenced, read() is ok and that plate's part of the
// sample keeps its last delivered value and stamp.
#include <memory>
#include <vector>

#include "drivers/interfaces.hpp"
#include "sim/fault_injection/decorator.hpp"
#include "sim/fault_injection/sensor_faults.hpp"
#include "sim/world.hpp"

namespace stance::sim::faults {

class FaultyForcePlates final : public Decorated<drivers::ForcePlates> {
 public:
  // `faults` may hold faults of any device; only force_plate.left/right ones are used.
  FaultyForcePlates(std::unique_ptr<drivers::ForcePlates> inner, const Subject& world,
                    const std::vector<ScheduledFault>& faults);

 protected:
  drivers::IoResult do_read(ForcePlateSample& sample) override;

 private:
  struct Plate {
    SampleGate<PlateSample> gate;
    ValueFaults values;
    PlateSample delivered{};
    bool have = false;
  };
  static Plate make_plate(TargetDevice device, const std::vector<ScheduledFault>& faults);
  static bool pass_plate(Plate& plate, Nanos now, const PlateSample& fresh);

  const Subject& world_;
  Plate left_, right_;
};

// Both handles are one sample: `walker` faults hit both, walker.left / walker.right one.
class FaultyWalkerHandles final : public Decorated<drivers::WalkerHandles> {
 public:
  FaultyWalkerHandles(std::unique_ptr<drivers::WalkerHandles> inner, const Subject& world,
                      const std::vector<ScheduledFault>& faults);

 protected:
  drivers::IoResult do_read(WalkerSample& sample) override;

 private:
  const Subject& world_;
  SampleGate<WalkerSample> gate_;
  ValueFaults values_;  // [left x y z, right x y z]
};

// Value faults change joint angles (rad); stuck and nan also freeze or blank the velocity.
class FaultyJointSensors final : public Decorated<drivers::JointSensors> {
 public:
  FaultyJointSensors(std::unique_ptr<drivers::JointSensors> inner, const Subject& world,
                     const std::vector<ScheduledFault>& faults);

 protected:
  drivers::IoResult do_read(JointSample& sample) override;

 private:
  const Subject& world_;
  SampleGate<JointSample> gate_;
  ValueFaults values_;  // [9 angles, 9 velocities]
};

}  // namespace stance::sim::faults
