// The kinematic sit-to-stand and stand-to-sit transfers, the release of the balance dynamics
// and the poses they use (see world.hpp).
#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "core/units.hpp"
#include "sim/world.hpp"
#include "sim/world_dynamics.hpp"

namespace stance::sim {

namespace {

constexpr std::size_t kR = static_cast<std::size_t>(Side::right);
constexpr std::size_t kL = static_cast<std::size_t>(Side::left);
// Re-solve the standing posture during a rise (coarsely: it steers a kinematic blend).
constexpr Nanos kResolveEvery = from_ms(100);

std::size_t j(Joint joint) { return static_cast<std::size_t>(joint); }

}  // namespace

void World::begin_rise(Nanos now, Nanos duration) {
  advance_to(now);
  check_transfer_duration("begin_rise", duration);
  if (phase_ == SubjectPhase::fallen) {
    throw std::logic_error("begin_rise: the subject has fallen; begin_sit first (back to the chair)");
  }
  if (phase_ == SubjectPhase::rising || phase_ == SubjectPhase::standing) return;
  transfer_ = Transfer{};
  transfer_.kind = TransferKind::rise;
  transfer_.start = physics_time_;
  transfer_.duration = duration;
  transfer_.from = phase_ == SubjectPhase::lowering ? pose_ : seated_pose();
  transfer_.to = solve_standing_pose(transfer_.walker_hold_n, kCoarseScanSteps);
  transfer_.solved_at = physics_time_;
  phase_ = SubjectPhase::rising;
  pose_ = transfer_.from;
  update_truth();
}

void World::begin_sit(Nanos now, Nanos duration) {
  advance_to(now);
  check_transfer_duration("begin_sit", duration);
  if (phase_ == SubjectPhase::seated) return;
  const BodyPose from = phase_ == SubjectPhase::standing ? current_pose() : pose_;
  transfer_ = Transfer{};
  transfer_.kind = TransferKind::sit;
  transfer_.start = physics_time_;
  transfer_.duration = duration;
  transfer_.from = from;
  transfer_.to = seated_pose();
  phase_ = SubjectPhase::lowering;
  pose_ = from;
  update_truth();
}

void World::step_transfer(Nanos t) {
  if (transfer_.kind == TransferKind::rise && t - transfer_.solved_at >= kResolveEvery) {
    // The stimulation ramps up during the rise: aim for what it will hold now.
    transfer_.to = solve_standing_pose(transfer_.walker_hold_n, kCoarseScanSteps);
    transfer_.solved_at = t;
  }
  const double s = smoothstep(static_cast<double>(t - transfer_.start) /
                              static_cast<double>(transfer_.duration));
  pose_ = blend(transfer_.from, transfer_.to, s);
  recompute_cops(pose_.ground, profile_.plates);
  ground_ = pose_.ground;
  walker_force_ = pose_.walker_force_n;
  update_truth();
  if (t >= transfer_.start + transfer_.duration) {
    if (transfer_.kind == TransferKind::rise) {
      release();
    } else {
      phase_ = SubjectPhase::seated;
      pose_ = seated_pose();
      ground_ = pose_.ground;
      walker_force_ = {};
      ue_.reset();
      update_truth();
    }
  }
}

void World::release() {
  Vec2 hold{};
  const BodyPose p = solve_standing_pose(hold);
  solved_target_mm_ = target_mm_;
  com_reference_m_ = com_reference_filtered_m_ = {p.com_m.x, p.com_m.y};
  cop_reference_m_ = cop_reference_filtered_m_ = p.ground.cop_m;
  sag_ = p.sagittal;
  cor_ = p.coronal;
  knees_ = {};
  phase_ = SubjectPhase::standing;
  joint_delay_.clear();
  ground_ = p.ground;
  walker_force_ = p.walker_force_n;
  if (options_.walker) ue_.hold(hold, walker_errors(sag_, cor_).error);
  update_truth();
}

BodyPose World::pose_of(const SagittalState& sag, const CoronalState& cor,
                        Vec3 walker_force) const {
  BodyPose p = kinematic_pose(sag, cor, walker_force);
  const std::array<KneeState, 2> locked{};
  p.ground = evaluate(sag, cor, locked, walker_force, {}, 0, 0, 0).ground;
  return p;
}

BodyPose World::kinematic_pose(const SagittalState& sag, const CoronalState& cor,
                               Vec3 walker_force) const {
  BodyPose p;
  p.sagittal = sag;
  p.coronal = cor;
  p.walker_force_n = walker_force;
  p.com_m = whole_body_com(sag, cor);
  p.shoulder_m = shoulder_position(sag, cor);
  const HipAbduction abd = cor_model_.hip_abduction(cor);
  p.joint_angle[j(Joint::trunk_pitch)] = -sag.hat;
  p.joint_angle[j(Joint::r_ankle_pf)] = -sag.leg;
  p.joint_angle[j(Joint::l_ankle_pf)] = -sag.leg;
  p.joint_angle[j(Joint::r_hip_fe)] = -sag.hip_flexion();
  p.joint_angle[j(Joint::l_hip_fe)] = -sag.hip_flexion();
  p.joint_angle[j(Joint::r_hip_ab)] = abd.right;
  p.joint_angle[j(Joint::l_hip_ab)] = abd.left;
  return p;
}

BodyPose World::current_pose() const {
  // The ground reaction is the one the last step computed (no static re-evaluation).
  BodyPose p = kinematic_pose(sag_, cor_, walker_force_);
  p.ground = ground_;
  p.joint_angle[j(Joint::r_knee_fe)] = -knees_[kR].flexion;
  p.joint_angle[j(Joint::l_knee_fe)] = -knees_[kL].flexion;
  return p;
}

BodyPose World::seated_pose() const {
  // In the chair: thighs horizontal, knees and hips at 90 deg, shanks and trunk upright; the
  // feet carry their own weight and part of the shanks', 20 % of body weight in all, the
  // shank load passing through the ankle (seed-free assumption of a typical seated posture).
  BodyPose p;
  const double half_pi = std::numbers::pi / 2.0;
  p.joint_angle[j(Joint::r_hip_fe)] = -half_pi;
  p.joint_angle[j(Joint::l_hip_fe)] = -half_pi;
  p.joint_angle[j(Joint::r_knee_fe)] = -half_pi;
  p.joint_angle[j(Joint::l_knee_fe)] = -half_pi;
  const Anthropometry& a = body_;
  const double hip_x = -a.thigh_length;
  const double yl = cor_model_.y_left_ankle();
  const double yr = cor_model_.y_right_ankle();
  const double mx = a.hat_mass * hip_x + 2.0 * a.thigh_mass * (-0.567 * a.thigh_length) +
                    2.0 * a.foot_mass * a.foot_com_x;
  const double mz = a.hat_mass * (a.knee_z + a.hat_com) + 2.0 * a.thigh_mass * a.knee_z +
                    2.0 * a.shank_mass * (a.ankle_z + 0.567 * a.shank_length) +
                    2.0 * a.foot_mass * a.foot_com_z;
  p.com_m = {mx / a.mass_kg, a.foot_mass * (yl + yr) / a.mass_kg, mz / a.mass_kg};
  p.shoulder_m = {hip_x, 0.0, a.knee_z + a.shoulder_above_hip};
  GroundInputs gi;
  gi.fz = 0.2 * a.weight_n();
  gi.ankle_y[kL] = yl;
  gi.ankle_y[kR] = yr;
  gi.load_moment = 0.5 * gi.fz * (yl + yr);
  gi.ankle_height = a.ankle_z;
  gi.foot_weight_n = a.foot_mass * kGravity;
  gi.foot_com_x = a.foot_com_x;
  p.ground = solve_ground_reaction(gi, profile_.plates);
  return p;
}

void World::update_truth() {
  Truth& t = truth_;
  t.phase = phase_;
  t.seated = phase_ == SubjectPhase::seated || phase_ == SubjectPhase::rising ||
             phase_ == SubjectPhase::lowering;
  t.cop_m = ground_.cop_m;
  t.plates_fz_n = ground_.fz;
  t.walker_force_n = walker_force_;
  t.pull_force_n = pull_force_;
  if (phase_ == SubjectPhase::standing) {
    t.com_m = whole_body_com(sag_, cor_);
    t.shoulder_m = shoulder_position(sag_, cor_);
    t.ankle_pitch_rad = sag_.leg;
    t.hip_pitch_rad = sag_.hip_flexion();
    t.trunk_pitch_rad = sag_.hat;
    t.coronal_rad = cor_.sway;
    t.knee_flexion_left_rad = knees_[kL].flexion;
    t.knee_flexion_right_rad = knees_[kR].flexion;
    const HipAbduction abd = cor_model_.hip_abduction(cor_);
    t.hip_abduction_left_rad = abd.left;
    t.hip_abduction_right_rad = abd.right;
  } else {
    const BodyPose& p = pose_;
    t.com_m = p.com_m;
    t.shoulder_m = p.shoulder_m;
    t.ankle_pitch_rad = -p.joint_angle[j(Joint::r_ankle_pf)];
    t.hip_pitch_rad = -p.joint_angle[j(Joint::r_hip_fe)];
    t.trunk_pitch_rad = -p.joint_angle[j(Joint::trunk_pitch)];
    t.coronal_rad = p.coronal.sway;
    t.knee_flexion_left_rad = -p.joint_angle[j(Joint::l_knee_fe)];
    t.knee_flexion_right_rad = -p.joint_angle[j(Joint::r_knee_fe)];
    t.hip_abduction_left_rad = p.joint_angle[j(Joint::l_hip_ab)];
    t.hip_abduction_right_rad = p.joint_angle[j(Joint::r_hip_ab)];
  }
  t.com_ground_m = {t.com_m.x, t.com_m.y};
}

}  // namespace stance::sim
