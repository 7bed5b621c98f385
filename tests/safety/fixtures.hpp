#pragma once
// A small profile and healthy sensor frames, stepped in virtual time at 100 Hz, for the
// safety checks' tests. Sensor values carry seeded noise, as real ones do (frozen checks).
#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <vector>

#include "config/profile.hpp"
#include "core/sensors.hpp"
#include "core/stimulation.hpp"
#include "safety/check_context.hpp"
#include "safety/safe_stim_command.hpp"

namespace stance::safety::testing {

constexpr Nanos kTick = from_ms(10);

inline config::Profile small_profile() {
  config::Profile p;
  p.subject.name = "T1";
  p.subject.mass_kg = 70.0;  // W = 686.7 N
  p.limits.hardware_pw_max_us = 250;
  p.limits.slew_limit_us_per_s = 2500.0;  // 25 us per 10 ms tick
  p.limits.standing_time_limit_s = 60.0;
  p.limits.electrode[static_cast<int>(config::Electrode::intramuscular)] = {20.0, 5.0};
  p.limits.electrode[static_cast<int>(config::Electrode::surface)] = {100.0, 10.0};
  p.base_of_support_mm = {{-64, 156}, {191, 156}, {191, -156}, {-64, -156}};
  p.postures = {{"erect", 0.0, 0.0, 10.0}};
  config::Muscle gs;
  gs.name = "r_gs";
  gs.channel = 13;
  gs.function = config::MuscleFunction::controlled;
  gs.plane = config::Plane::ap;
  gs.direction = -1;
  gs.p_norm_us = 10;
  gs.p_max_us = 36;
  gs.amplitude_ma = 20.0;
  config::Muscle te;  // surface: 100 mA, so 10 uC caps PW at 100 us below p_max 250
  te.name = "r_te";
  te.channel = 5;
  te.function = config::MuscleFunction::postural;
  te.p_norm_us = 40;
  te.p_max_us = 250;
  te.amplitude_ma = 100.0;
  te.electrode = config::Electrode::surface;
  p.muscles = {gs, te};
  return p;
}

// Healthy sensors of a subject standing (or seated) quietly, a new sample every tick.
class Sensors {
 public:
  explicit Sensors(const config::Profile& p, std::uint64_t seed = 1)
      : weight_(p.subject.weight_n()), rng_(seed) {
    for (const config::Muscle& m : p.muscles) {
      stim.channels.push_back({m.channel, 0, 0.0, ChannelState::ok});
    }
  }

  // Fresh samples at `now`: per-plate load `share` x W each, the walker carrying the rest.
  void sample(Nanos now, bool standing) {
    const double share = standing ? 0.46 : 0.10;
    ++seq_;
    // Standing, each foot's CoP sits standing_cop_x_m ahead of the plate centre (CoP_x =
    // -My/Fz, design.md), where S1's erect target is.
    const double cop_x = standing ? standing_cop_x_m : 0.0;
    auto wrench = [&](double fz) {
      return Wrench{noise(0.8), noise(0.8), fz + noise(1.5), noise(0.1), -cop_x * fz + noise(0.1),
                    noise(0.05)};
    };
    plates.left = {wrench(share * weight_), now, seq_};
    plates.right = {wrench(share * weight_), now, seq_};
    const double walker_z = standing ? 0.04 * weight_ : 0.0;
    walker.left = {noise(0.5), noise(0.5), walker_z + noise(0.5)};
    walker.right = {noise(0.5), noise(0.5), walker_z + noise(0.5)};
    walker.stamp = now;
    walker.sequence = seq_;
    for (std::size_t i = 0; i < kJointCount; ++i) {
      joints.angle[i] = noise(0.0035);
      joints.velocity[i] = noise(0.0175);
    }
    joints.stamp = now;
    joints.sequence = seq_;
    actuator.stamp = now;
    stim.stamp = now;
  }

  // The stimulator applies `c` exactly (readback agrees).
  void apply(const SafeStimCommand& c) {
    for (std::size_t i = 0; i < c.channels().size() && i < stim.channels.size(); ++i) {
      stim.channels[i].applied_pw_us = c.channels()[i].pw_us;
      stim.channels[i].applied_amplitude_ma = c.channels()[i].amplitude_ma;
    }
  }

  SensorView view() const { return {plates, walker, joints, actuator, stim}; }
  double weight() const { return weight_; }

  double standing_cop_x_m = 0.020;
  ForcePlateSample plates{};
  WalkerSample walker{};
  JointSample joints{};
  ActuatorStatus actuator{};
  StimulatorStatus stim{};

 private:
  double noise(double sigma) { return sigma * normal_(rng_); }
  double weight_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  std::uint32_t seq_ = 0;
};

inline CheckContext standing_at(Nanos now) {
  CheckContext c;
  c.now = now;
  c.standing = true;
  c.standing_stimulation = true;
  c.cop_mm = Vec2{20.0, 0.0};
  return c;
}

inline CheckContext seated_at(Nanos now) {
  CheckContext c;
  c.now = now;
  c.seated = true;
  return c;
}

}  // namespace stance::safety::testing
