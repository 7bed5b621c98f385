#include "sim/fault_injection/fault_injector.hpp"

#include <memory>

#include <fmt/format.h>

#include "sim/fault_injection/faulty_sensors.hpp"
#include "sim/fault_injection/subject_engine_fault.hpp"
#include "sim/noise.hpp"
#include "sim/sim_drivers.hpp"

namespace stance::sim::faults {

namespace {
// Streams of derive_seed() reserved for faults, away from the World's own streams.
constexpr std::uint64_t kFaultStreamBase = 0xFA17'0000ull;

template <class Sim, class Interface>
void require_simulated(const std::unique_ptr<Interface>& driver, std::string_view role) {
  if (driver == nullptr) {
    throw std::logic_error(fmt::format("fault injection: the driver set has no {}", role));
  }
  if (dynamic_cast<const Sim*>(driver.get()) == nullptr) {
    throw InjectionRefused(fmt::format(
        "fault injection refused: the {} driver '{}' is not a simulated driver; faults are "
        "injected only in simulation, never into real hardware",
        role, driver->device_name()));
  }
  if (driver->lifecycle() != drivers::Lifecycle::unconfigured) {
    throw std::logic_error(fmt::format(
        "fault injection: the {} driver '{}' is already {}; install the injector before the "
        "drivers are brought up",
        role, driver->device_name(), drivers::to_string(driver->lifecycle())));
  }
}
}  // namespace

std::string check_against_profile(const FaultSpec& spec, const config::Profile& profile) {
  if (!spec.target.channel) return {};
  std::string channels;
  for (const config::Muscle& m : profile.muscles) {
    if (m.channel == *spec.target.channel) return {};
    if (!channels.empty()) channels += ", ";
    channels += fmt::format("{} ({})", m.channel, m.name);
  }
  return fmt::format("the profile has no stimulator channel {} (its channels: {})",
                     *spec.target.channel, channels);
}

FaultInjector::FaultInjector(std::vector<FaultSpec> faults, std::uint64_t seed)
    : specs_(std::move(faults)) {
  for (std::size_t i = 0; i < specs_.size(); ++i) {
    const std::vector<SpecProblem> problems = check_spec(specs_[i]);
    if (!problems.empty()) {
      throw std::invalid_argument(fmt::format("fault {} ({}): {}: {}", i + 1, specs_[i].describe(),
                                              problems.front().key, problems.front().rule));
    }
    scheduled_.push_back({specs_[i], derive_seed(seed, kFaultStreamBase + i)});
  }
  corrupted_.assign(specs_.size(), false);
}

void FaultInjector::install(drivers::DriverSet& set, Subject& world) {
  if (installed_) throw std::logic_error("fault injection: install() called twice");
  // Check everything before changing anything.
  require_simulated<SimStimulator>(set.stimulator, "stimulator");
  require_simulated<SimForcePlates>(set.force_plates, "force plate");
  require_simulated<SimWalkerHandles>(set.walker, "walker handle");
  require_simulated<SimJointSensors>(set.joints, "joint sensor");
  require_simulated<SimActuator>(set.actuator, "actuator");
  for (const FaultSpec& s : specs_) {
    const std::string problem = check_against_profile(s, world.profile());
    if (!problem.empty()) {
      throw std::invalid_argument(fmt::format("fault '{}': {}", s.target.text, problem));
    }
    if (const std::string engine = check_engine_target(s, world); !engine.empty()) {
      throw std::invalid_argument(fmt::format("fault {}: {}", s.describe(), engine));
    }
  }
  auto stimulator = std::make_unique<FaultyStimulator>(std::move(set.stimulator), world, scheduled_);
  stimulator_ = stimulator.get();
  set.stimulator = std::move(stimulator);
  set.force_plates =
      std::make_unique<FaultyForcePlates>(std::move(set.force_plates), world, scheduled_);
  set.walker = std::make_unique<FaultyWalkerHandles>(std::move(set.walker), world, scheduled_);
  set.joints = std::make_unique<FaultyJointSensors>(std::move(set.joints), world, scheduled_);
  set.actuator = std::make_unique<FaultyActuator>(std::move(set.actuator), world, scheduled_);
  subject_ = &world;
  installed_ = true;
}

std::vector<const FaultSpec*> FaultInjector::corrupt_subject_until(Nanos t) {
  if (!installed_) throw std::logic_error("fault injection: corrupt_subject_until() before install()");
  std::vector<const FaultSpec*> written;
  if (!engine_integrating(*subject_)) return written;
  for (std::size_t i = 0; i < specs_.size(); ++i) {
    const FaultSpec& s = specs_[i];
    if (s.target.device != TargetDevice::subject_engine || corrupted_[i] || s.onset > t) continue;
    corrupt_engine_state(s, *subject_);
    corrupted_[i] = true;
    written.push_back(&s);
  }
  return written;
}

std::vector<const FaultSpec*> FaultInjector::unwritten_subject_faults() const {
  std::vector<const FaultSpec*> out;
  for (std::size_t i = 0; i < specs_.size(); ++i) {
    if (specs_[i].target.device == TargetDevice::subject_engine && !corrupted_[i]) {
      out.push_back(&specs_[i]);
    }
  }
  return out;
}

bool FaultInjector::any_active(TargetDevice d, Mode m, Nanos t) const {
  for (const FaultSpec& s : specs_) {
    if (s.target.device == d && s.mode == m && s.active_at(t)) return true;
  }
  return false;
}

bool FaultInjector::loop_stalled(Nanos t) const {
  return any_active(TargetDevice::control_loop, Mode::stall, t);
}

bool FaultInjector::estop_pressed(Nanos t) const {
  return any_active(TargetDevice::estop_input, Mode::press, t);
}

std::vector<const FaultSpec*> FaultInjector::active_at(Nanos t) const {
  std::vector<const FaultSpec*> out;
  for (const FaultSpec& s : specs_) {
    if (s.active_at(t)) out.push_back(&s);
  }
  return out;
}

}  // namespace stance::sim::faults
