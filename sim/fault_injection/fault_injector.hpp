#pragma once
// The fault injector of issue 4: one object holding a run's faults that puts a fault-injecting
// decorator in front of every simulated driver, and answers the two questions the scenario
// runner asks of faults that are not in a driver (is the control loop stalled, is the e-stop
// button pressed). Faults exist only in simulation: install() refuses any driver that is not
// one of sim/sim_drivers.hpp's, so a hardware composition cannot be fault-injected.
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "config/profile.hpp"
#include "core/time.hpp"
#include "drivers/interfaces.hpp"
#include "sim/fault_injection/fault_spec.hpp"
#include "sim/fault_injection/faulty_outputs.hpp"
#include "sim/world.hpp"

namespace stance::sim::faults {

// Thrown when injection is asked of a driver that is not simulated.
class InjectionRefused : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// What is wrong with `spec` for `profile` (a stimulator channel the profile does not have),
// or empty. check_spec() covers everything that does not need the profile.
std::string check_against_profile(const FaultSpec& spec, const config::Profile& profile);

class FaultInjector {
 public:
  // `seed` makes every random stream (noise, drop, rates); each fault gets its own stream, so
  // adding a fault never changes another's numbers. Throws std::invalid_argument naming the
  // fault and the rule for a spec check_spec() rejects.
  FaultInjector(std::vector<FaultSpec> faults, std::uint64_t seed);
  FaultInjector(const FaultInjector&) = delete;
  FaultInjector& operator=(const FaultInjector&) = delete;

  // Replaces each driver of `set` by a decorator owning it. Every driver must be the
  // simulated one made for `world` (sim::make_sim_drivers) and not yet configured; otherwise
  // InjectionRefused (not simulated) or std::logic_error (already configured), and `set` is
  // unchanged. Throws std::invalid_argument for a channel the profile does not have, or a
  // subject_engine fault when `world` is not the 3-D subject. Call once. The injector keeps a
  // reference to `world` for corrupt_subject_until().
  void install(drivers::DriverSet& set, Subject& world);

  // Writes every subject_engine fault whose onset is at or before t, and that was not written
  // yet, into the subject's engine state (subject_engine_fault.hpp), provided the engine is
  // integrating now (engine_integrating: the subject stands); returns those faults. Call with
  // the time the subject has reached, before advancing it, so the engine integrates the
  // corrupted state on its way on. Throws std::logic_error before install().
  std::vector<const FaultSpec*> corrupt_subject_until(Nanos t);
  // The subject_engine faults not written yet (their onset not reached, or the subject not
  // standing since), for the run's report.
  std::vector<const FaultSpec*> unwritten_subject_faults() const;

  // The control loop misses its ticks while a control_loop stall is active.
  bool loop_stalled(Nanos t) const;
  // The e-stop input reads pressed while an estop_input press is active.
  bool estop_pressed(Nanos t) const;
  // Faults active at t (for reports).
  std::vector<const FaultSpec*> active_at(Nanos t) const;

  const std::vector<FaultSpec>& faults() const { return specs_; }
  // The installed stimulator decorator (null before install()).
  const FaultyStimulator* stimulator() const { return stimulator_; }

 private:
  bool any_active(TargetDevice d, Mode m, Nanos t) const;

  std::vector<FaultSpec> specs_;
  std::vector<ScheduledFault> scheduled_;
  bool installed_ = false;
  const FaultyStimulator* stimulator_ = nullptr;
  Subject* subject_ = nullptr;
  std::vector<bool> corrupted_;  // per spec: its subject_engine fault has been written
};

}  // namespace stance::sim::faults
