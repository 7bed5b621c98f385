#include "sim/subject_sensors.hpp"

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "sim/subject_noise.hpp"

namespace stance::sim {

Wrench noisy_plate_wrench(const Wrench& w, double k, Rng& rng) {
  using namespace noise;  // NOLINT: the shared sensor noise sizes
  // Braced initialisation evaluates left to right: the normals are drawn fx, fy, ... mz.
  return Wrench{w.fx + k * kPlateForceN * rng.normal(),     w.fy + k * kPlateForceN * rng.normal(),
                w.fz + k * kPlateVerticalN * rng.normal(),  w.mx + k * kPlateMomentNm * rng.normal(),
                w.my + k * kPlateMomentNm * rng.normal(),   w.mz + k * kPlateFreeMomentNm * rng.normal()};
}

void noisy_walker_sample(Vec3 total, double k, Rng& rng, WalkerSample& out) {
  using noise::kHandleN;
  const Vec3 half{0.5 * total.x, 0.5 * total.y, 0.5 * total.z};
  const auto noisy = [&](Vec3 f) {
    return Vec3{f.x + k * kHandleN * rng.normal(), f.y + k * kHandleN * rng.normal(),
                f.z + k * kHandleN * rng.normal()};
  };
  out.left = noisy(half);
  out.right = noisy(half);
}

void noisy_joint_sample(const JointState& state, const config::JointSensorModel& sensors, double k,
                        Rng& rng, Nanos now, std::uint32_t sequence, JointSample& out) {
  const double angle_sigma = k * sensors.noise_rad;
  const double rate_sigma = k * sensors.noise_rad_s;
  for (std::size_t i = 0; i < kJointCount; ++i) {
    out.angle[i] = state.angle[i] + angle_sigma * rng.normal();
    out.velocity[i] = state.rate[i] + rate_sigma * rng.normal();
  }
  out.stamp = now;
  out.sequence = sequence;
}

void fill_stimulator_status(const MuscleBank& muscles, Nanos now, StimulatorStatus& status) {
  std::vector<ChannelStatus> channels = std::move(status.channels);
  status = StimulatorStatus{};  // every other field as a fresh status has it
  channels.clear();
  for (const MuscleUnit& u : muscles.units()) {
    ChannelStatus c;
    c.channel = u.channel;
    c.applied_pw_us = u.applied_pw_us;
    c.applied_amplitude_ma = u.applied_amplitude_ma;
    c.state = ChannelState::ok;
    channels.push_back(c);
  }
  status.channels = std::move(channels);
  status.stamp = now;
}

void check_stimulation(const MuscleBank& muscles,
                       const std::vector<safety::ChannelCommand>& channels) {
  for (const safety::ChannelCommand& c : channels) {
    if (muscles.index_of_channel(c.channel) == muscles.size()) {
      throw std::invalid_argument("simulated stimulator: channel " + std::to_string(c.channel) +
                                  " is not in the profile");
    }
    if (c.pw_us < 0 || !(c.amplitude_ma >= 0.0) || !std::isfinite(c.amplitude_ma)) {
      throw std::invalid_argument("simulated stimulator: channel " + std::to_string(c.channel) +
                                  ": PW " + std::to_string(c.pw_us) + " us / amplitude " +
                                  std::to_string(c.amplitude_ma) +
                                  " mA is negative or not finite");
    }
  }
}

void check_transfer_duration(std::string_view what, Nanos duration) {
  if (duration <= 0) {
    throw std::invalid_argument(std::string(what) + ": duration must be > 0 ns, got " +
                                std::to_string(duration));
  }
}

}  // namespace stance::sim
