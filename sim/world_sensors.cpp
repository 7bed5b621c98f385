// What the simulated sensors report: the true plate wrenches, walker forces and joint angles
// plus seeded white noise, stamped with world time.
#include <utility>
#include <vector>

#include "core/units.hpp"
#include "sim/subject_noise.hpp"
#include "sim/world.hpp"

namespace stance::sim {

namespace {

using namespace noise;  // NOLINT: the shared sensor noise sizes

constexpr std::size_t kR = static_cast<std::size_t>(Side::right);
constexpr std::size_t kL = static_cast<std::size_t>(Side::left);

// True when a new sample is due (first call, or the world moved on since the last one).
bool next_sample(bool& taken, Nanos& stamp, std::uint32_t& sequence, Nanos now) {
  if (taken && stamp == now) return false;
  taken = true;
  stamp = now;
  ++sequence;
  return true;
}

}  // namespace

ForcePlateSample World::plates() {
  SampleState& s = plate_state_;
  if (!next_sample(s.taken, s.stamp, s.sequence, now_)) return plate_sample_;
  const double k = options_.sensor_noise_scale;
  const auto noisy = [&](const Wrench& w) {
    return Wrench{w.fx + k * kPlateForceN * sensor_rng_.normal(),
                  w.fy + k * kPlateForceN * sensor_rng_.normal(),
                  w.fz + k * kPlateVerticalN * sensor_rng_.normal(),
                  w.mx + k * kPlateMomentNm * sensor_rng_.normal(),
                  w.my + k * kPlateMomentNm * sensor_rng_.normal(),
                  w.mz + k * kPlateFreeMomentNm * sensor_rng_.normal()};
  };
  plate_sample_.left = {noisy(ground_.foot[kL].wrench), now_, s.sequence};
  plate_sample_.right = {noisy(ground_.foot[kR].wrench), now_, s.sequence};
  return plate_sample_;
}

WalkerSample World::walker() {
  SampleState& s = walker_state_;
  if (!next_sample(s.taken, s.stamp, s.sequence, now_)) return walker_sample_;
  const double k = options_.sensor_noise_scale;
  // The arms share the load equally between the handles.
  const Vec3 half{0.5 * walker_force_.x, 0.5 * walker_force_.y, 0.5 * walker_force_.z};
  const auto noisy = [&](Vec3 f) {
    return Vec3{f.x + k * kHandleN * sensor_rng_.normal(), f.y + k * kHandleN * sensor_rng_.normal(),
                f.z + k * kHandleN * sensor_rng_.normal()};
  };
  walker_sample_.left = noisy(half);
  walker_sample_.right = noisy(half);
  walker_sample_.stamp = now_;
  walker_sample_.sequence = s.sequence;
  return walker_sample_;
}

JointState World::true_joints() const {
  JointState j;
  if (phase_ == SubjectPhase::standing) {
    j.angle = current_pose().joint_angle;
    const HipAbduction abd = cor_model_.hip_abduction(cor_);
    const auto at = [](Joint jt) { return static_cast<std::size_t>(jt); };
    j.rate[at(Joint::trunk_pitch)] = -sag_.hat_rate;
    j.rate[at(Joint::r_ankle_pf)] = j.rate[at(Joint::l_ankle_pf)] = -sag_.leg_rate;
    j.rate[at(Joint::r_knee_fe)] = -knees_[kR].flexion_rate;
    j.rate[at(Joint::l_knee_fe)] = -knees_[kL].flexion_rate;
    j.rate[at(Joint::r_hip_fe)] = j.rate[at(Joint::l_hip_fe)] = -sag_.hip_flexion_rate();
    j.rate[at(Joint::r_hip_ab)] = abd.right_rate;
    j.rate[at(Joint::l_hip_ab)] = abd.left_rate;
  } else {
    j.angle = pose_.joint_angle;  // kinematic transfers are reported at rest
  }
  return j;
}

JointSample World::joints() {
  SampleState& s = joint_state_;
  if (!next_sample(s.taken, s.stamp, s.sequence, now_)) return joint_sample_;
  const JointState now = true_joints();
  const JointState& j = phase_ == SubjectPhase::standing ? joint_delay_.read(now) : now;
  const double k = options_.sensor_noise_scale;
  const double angle_sigma = k * profile_.joint_sensors.noise_rad;
  const double rate_sigma = k * profile_.joint_sensors.noise_rad_s;
  for (std::size_t i = 0; i < kJointCount; ++i) {
    joint_sample_.angle[i] = j.angle[i] + angle_sigma * sensor_rng_.normal();
    joint_sample_.velocity[i] = j.rate[i] + rate_sigma * sensor_rng_.normal();
  }
  joint_sample_.stamp = now_;
  joint_sample_.sequence = s.sequence;
  return joint_sample_;
}

ActuatorStatus World::actuator() { return actuator_.status(now_); }

void World::read_stimulator_status(StimulatorStatus& status) {
  std::vector<ChannelStatus> channels = std::move(status.channels);
  status = StimulatorStatus{};  // every other field as a fresh status has it
  channels.clear();
  for (const MuscleUnit& u : muscles_.units()) {
    ChannelStatus c;
    c.channel = u.channel;
    c.applied_pw_us = u.applied_pw_us;
    c.applied_amplitude_ma = u.applied_amplitude_ma;
    c.state = ChannelState::ok;
    channels.push_back(c);
  }
  status.channels = std::move(channels);
  status.stamp = now_;
}

}  // namespace stance::sim
