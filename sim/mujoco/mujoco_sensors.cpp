// What the 3-D subject's simulated sensors report: the welds' plate wrenches, the walker's
// force and the 9 sensed joints, with the same seeded noise as rung 1 (sim/subject_noise.hpp).
// While the engine is in fault the readings are still produced (the drivers report the
// fault, sim/sim_drivers.cpp), from the pose the harness holds.
#include "sim/mujoco/mujoco_subject.hpp"
#include "sim/subject_sensors.hpp"

namespace stance::sim {

namespace {

using mujoco::Hinge;
constexpr std::size_t kR = static_cast<std::size_t>(Side::right);
constexpr std::size_t kL = static_cast<std::size_t>(Side::left);
constexpr std::size_t j_(Joint j) { return static_cast<std::size_t>(j); }

}  // namespace

ForcePlateSample MujocoSubject::plates() {
  SampleClock& s = plate_state_;
  if (!s.next(now_)) return plate_sample_;
  const double k = options_.sensor_noise_scale;
  plate_sample_.left = {noisy_plate_wrench(foot_wrench_[kL], k, sensor_rng_), now_, s.sequence};
  plate_sample_.right = {noisy_plate_wrench(foot_wrench_[kR], k, sensor_rng_), now_, s.sequence};
  return plate_sample_;
}

WalkerSample MujocoSubject::walker() {
  SampleClock& s = walker_state_;
  if (!s.next(now_)) return walker_sample_;
  noisy_walker_sample(walker_force_, options_.sensor_noise_scale, sensor_rng_, walker_sample_);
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
  SampleClock& s = joint_state_;
  if (!s.next(now_)) return joint_sample_;
  const JointState now = true_joints();
  const JointState& j = phase_ == SubjectPhase::standing ? joint_delay_.read(now) : now;
  noisy_joint_sample(j, profile_.joint_sensors, options_.sensor_noise_scale, sensor_rng_, now_,
                     s.sequence, joint_sample_);
  return joint_sample_;
}

ActuatorStatus MujocoSubject::actuator() { return actuator_.status(now_); }

void MujocoSubject::read_stimulator_status(StimulatorStatus& status) {
  fill_stimulator_status(muscles_, now_, status);
}

}  // namespace stance::sim
