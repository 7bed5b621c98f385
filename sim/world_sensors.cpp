// What the simulated sensors report: the true plate wrenches, walker forces and joint angles
// plus seeded white noise, stamped with world time.

#include "core/units.hpp"
#include "sim/subject_sensors.hpp"
#include "sim/world.hpp"

namespace stance::sim {

namespace {

constexpr std::size_t kR = static_cast<std::size_t>(Side::right);
constexpr std::size_t kL = static_cast<std::size_t>(Side::left);

}  // namespace

ForcePlateSample World::plates() {
  SampleClock& s = plate_state_;
  if (!s.next(now_)) return plate_sample_;
  const double k = options_.sensor_noise_scale;
  plate_sample_.left = {noisy_plate_wrench(ground_.foot[kL].wrench, k, sensor_rng_), now_, s.sequence};
  plate_sample_.right = {noisy_plate_wrench(ground_.foot[kR].wrench, k, sensor_rng_), now_, s.sequence};
  return plate_sample_;
}

WalkerSample World::walker() {
  SampleClock& s = walker_state_;
  if (!s.next(now_)) return walker_sample_;
  // The arms share the load equally between the handles.
  noisy_walker_sample(walker_force_, options_.sensor_noise_scale, sensor_rng_, walker_sample_);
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
  SampleClock& s = joint_state_;
  if (!s.next(now_)) return joint_sample_;
  const JointState now = true_joints();
  const JointState& j = phase_ == SubjectPhase::standing ? joint_delay_.read(now) : now;
  noisy_joint_sample(j, profile_.joint_sensors, options_.sensor_noise_scale, sensor_rng_, now_,
                     s.sequence, joint_sample_);
  return joint_sample_;
}

ActuatorStatus World::actuator() { return actuator_.status(now_); }

void World::read_stimulator_status(StimulatorStatus& status) {
  fill_stimulator_status(muscles_, now_, status);
}

}  // namespace stance::sim
