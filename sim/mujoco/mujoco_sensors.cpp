// What the 3-D subject's simulated sensors report: the welds' plate wrenches, the walker's
// force and the 9 sensed joints, with the same seeded noise as rung 1 (sim/subject_noise.hpp).
// While the engine is in fault the readings are still produced (the drivers report the
// fault, sim/sim_drivers.cpp), from the pose the harness holds.
#include <utility>
#include <vector>

#include "sim/mujoco/mujoco_subject.hpp"
#include "sim/subject_noise.hpp"

namespace stance::sim {

namespace {

using mujoco::Hinge;
using namespace noise;  // NOLINT: the shared sensor noise sizes
constexpr std::size_t kR = static_cast<std::size_t>(Side::right);
constexpr std::size_t kL = static_cast<std::size_t>(Side::left);
constexpr std::size_t j_(Joint j) { return static_cast<std::size_t>(j); }

bool next_sample(bool& taken, Nanos& stamp, std::uint32_t& sequence, Nanos now) {
  if (taken && stamp == now) return false;
  taken = true;
  stamp = now;
  ++sequence;
  return true;
}

}  // namespace

ForcePlateSample MujocoSubject::plates() {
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
  plate_sample_.left = {noisy(foot_wrench_[kL]), now_, s.sequence};
  plate_sample_.right = {noisy(foot_wrench_[kR]), now_, s.sequence};
  return plate_sample_;
}

WalkerSample MujocoSubject::walker() {
  SampleState& s = walker_state_;
  if (!next_sample(s.taken, s.stamp, s.sequence, now_)) return walker_sample_;
  const double k = options_.sensor_noise_scale;
  // The arms share the load equally between the handles (as rung 1).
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

JointState MujocoSubject::true_joints() const {
  JointState j;
  if (phase_ == SubjectPhase::standing) {
    j.angle = dynamic_pose().angle;
    j.rate[j_(Joint::trunk_pitch)] = -trunk_pitch_rate();
    j.rate[j_(Joint::r_ankle_pf)] = hinge_rate(Hinge::r_ankle_plantarflexion);
    j.rate[j_(Joint::l_ankle_pf)] = hinge_rate(Hinge::l_ankle_plantarflexion);
    j.rate[j_(Joint::r_knee_fe)] = -hinge_rate(Hinge::r_knee_flexion);
    j.rate[j_(Joint::l_knee_fe)] = -hinge_rate(Hinge::l_knee_flexion);
    j.rate[j_(Joint::r_hip_fe)] = -hinge_rate(Hinge::r_hip_flexion);
    j.rate[j_(Joint::l_hip_fe)] = -hinge_rate(Hinge::l_hip_flexion);
    j.rate[j_(Joint::r_hip_ab)] = hinge_rate(Hinge::r_hip_abduction);
    j.rate[j_(Joint::l_hip_ab)] = hinge_rate(Hinge::l_hip_abduction);
  } else {
    j.angle = shown_.angle;  // kinematic transfers and the harness are reported at rest
  }
  return j;
}

JointSample MujocoSubject::joints() {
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

ActuatorStatus MujocoSubject::actuator() { return actuator_.status(now_); }

void MujocoSubject::read_stimulator_status(StimulatorStatus& status) {
  std::vector<ChannelStatus> channels = std::move(status.channels);
  status = StimulatorStatus{};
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
