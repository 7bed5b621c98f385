// The 3-D subject's kinematics in the terms the rest of stance uses (centre of mass,
// shoulders, trunk pitch, the 9 sensed joints), the poses it shows while not simulated, and
// its ground truth.
#include <mujoco/mujoco.h>

#include <cmath>
#include <numbers>

#include "core/units.hpp"
#include "sim/mujoco/mujoco_subject.hpp"

namespace stance::sim {

namespace {
using mujoco::Hinge;
constexpr std::size_t kR = static_cast<std::size_t>(Side::right);
constexpr std::size_t kL = static_cast<std::size_t>(Side::left);
constexpr std::size_t j_(Joint j) { return static_cast<std::size_t>(j); }
Vec3 lerp(Vec3 a, Vec3 b, double s) {
  return {a.x + (b.x - a.x) * s, a.y + (b.y - a.y) * s, a.z + (b.z - a.z) * s};
}
}  // namespace

Vec3 MujocoSubject::com() const {
  const double* c = engine_.data->subtree_com;  // body 0 (the world): the whole model
  return {c[0], c[1], c[2]};
}

Vec3 MujocoSubject::shoulders() const {
  const double* p = engine_.data->site_xpos + 3 * shoulder_site_;
  return {p[0], p[1], p[2]};
}

Vec3 MujocoSubject::shoulder_velocity() const {
  double v[6];
  mj_objectVelocity(engine_.model, engine_.data, mjOBJ_SITE, shoulder_site_, v, 0);  // [angular, linear]
  return {v[3], v[4], v[5]};
}

double MujocoSubject::trunk_pitch() const {
  // The HAT's long axis (its frame's z, column 3 of the row-major xmat) tipped forward.
  const double* r = engine_.data->xmat + 9 * hat_body_;
  return std::atan2(r[2], r[8]);
}

double MujocoSubject::trunk_pitch_rate() const {
  // Angular velocity about +y tips +z toward +x: forward pitch.
  return engine_.data->cvel[6 * hat_body_ + 1];
}

MujocoSubject::StaticPose MujocoSubject::canonical_pose(double f) const {
  // Seated (f = 0): thighs horizontal, knees and hips at 90 deg, shanks and trunk upright, the
  // feet carrying their own weight and part of the shanks', 20 % of body weight in all (rung
  // 1's seated pose, sim/world_transfer.cpp). Standing (f = 1): the reference posture (qpos0)
  // with the arms' steady vertical support.
  StaticPose p;
  const double half_pi = std::numbers::pi / 2.0;
  for (const Joint jt : {Joint::r_hip_fe, Joint::l_hip_fe, Joint::r_knee_fe, Joint::l_knee_fe}) {
    p.angle[j_(jt)] = -(1.0 - f) * half_pi;
  }
  const double w = segments_.weight_n();
  const double support = options_.walker ? ue_.support_n() : 0.0;
  const double seated_fz = 0.1 * w, standing_fz = 0.5 * (w - support);
  const std::array<Vec2, 2> centre{profile_.plates.right_center_m, profile_.plates.left_center_m};
  for (std::size_t s = 0; s < 2; ++s) {
    const double fz = seated_fz + (standing_fz - seated_fz) * f;
    // Standing, each foot's CoP is below the centre of mass in x (its plate centre in y).
    const double cop_x = centre[s].x + (standing_com_.x - centre[s].x) * f;
    p.foot[s] = Wrench{0.0, 0.0, fz, 0.0, -(cop_x - centre[s].x) * fz, 0.0};
  }
  const double thigh = segments_.hip_z - segments_.knee_z;
  const Vec3 seated_com{standing_com_.x - 0.6 * thigh, standing_com_.y,
                        segments_.knee_z + 0.4 * (standing_com_.z - segments_.hip_z)};
  const Vec3 seated_shoulders{standing_shoulders_.x - thigh, standing_shoulders_.y,
                              standing_shoulders_.z - thigh};
  p.com = lerp(seated_com, standing_com_, f);
  p.shoulders = lerp(seated_shoulders, standing_shoulders_, f);
  p.walker = {0.0, 0.0, support * f};
  return p;
}

MujocoSubject::StaticPose MujocoSubject::dynamic_pose() const {
  StaticPose p;
  p.angle[j_(Joint::trunk_pitch)] = -trunk_pitch();
  p.angle[j_(Joint::r_ankle_pf)] = hinge_angle(Hinge::r_ankle_plantarflexion);
  p.angle[j_(Joint::l_ankle_pf)] = hinge_angle(Hinge::l_ankle_plantarflexion);
  p.angle[j_(Joint::r_knee_fe)] = -hinge_angle(Hinge::r_knee_flexion);
  p.angle[j_(Joint::l_knee_fe)] = -hinge_angle(Hinge::l_knee_flexion);
  p.angle[j_(Joint::r_hip_fe)] = -hinge_angle(Hinge::r_hip_flexion);
  p.angle[j_(Joint::l_hip_fe)] = -hinge_angle(Hinge::l_hip_flexion);
  p.angle[j_(Joint::r_hip_ab)] = hinge_angle(Hinge::r_hip_abduction);
  p.angle[j_(Joint::l_hip_ab)] = hinge_angle(Hinge::l_hip_abduction);
  p.foot = foot_wrench_;
  p.com = com();
  p.shoulders = shoulders();
  p.walker = walker_force_;
  return p;
}

MujocoSubject::StaticPose MujocoSubject::blend(const StaticPose& a, const StaticPose& b,
                                               double s) {
  StaticPose p;
  for (std::size_t i = 0; i < kJointCount; ++i) p.angle[i] = a.angle[i] + (b.angle[i] - a.angle[i]) * s;
  for (std::size_t f = 0; f < 2; ++f) {
    const Wrench& x = a.foot[f];
    const Wrench& y = b.foot[f];
    p.foot[f] = {x.fx + (y.fx - x.fx) * s, x.fy + (y.fy - x.fy) * s, x.fz + (y.fz - x.fz) * s,
                 x.mx + (y.mx - x.mx) * s, x.my + (y.my - x.my) * s, x.mz + (y.mz - x.mz) * s};
  }
  p.com = lerp(a.com, b.com, s);
  p.shoulders = lerp(a.shoulders, b.shoulders, s);
  p.walker = lerp(a.walker, b.walker, s);
  return p;
}

void MujocoSubject::show(const StaticPose& pose) {
  shown_ = pose;
  foot_wrench_ = pose.foot;
  walker_force_ = pose.walker;
  const std::array<Vec2, 2> centre{profile_.plates.right_center_m, profile_.plates.left_center_m};
  double fz = 0.0, x = 0.0, y = 0.0;
  for (std::size_t s = 0; s < 2; ++s) {
    fz += pose.foot[s].fz;
    x += centre[s].x * pose.foot[s].fz - pose.foot[s].my;
    y += centre[s].y * pose.foot[s].fz + pose.foot[s].mx;
  }
  if (fz > 1e-6) cop_m_ = {x / fz, y / fz};
}

void MujocoSubject::update_truth() {
  Truth& t = truth_;
  t.phase = phase_;
  t.seated = phase_ == SubjectPhase::seated || phase_ == SubjectPhase::rising ||
             phase_ == SubjectPhase::lowering;
  const bool simulated = phase_ == SubjectPhase::standing;
  const StaticPose p = simulated ? dynamic_pose() : shown_;
  t.com_m = p.com;
  t.com_ground_m = {p.com.x, p.com.y};
  t.ankle_pitch_rad = -0.5 * (p.angle[j_(Joint::r_ankle_pf)] + p.angle[j_(Joint::l_ankle_pf)]);
  t.hip_pitch_rad = -0.5 * (p.angle[j_(Joint::r_hip_fe)] + p.angle[j_(Joint::l_hip_fe)]);
  t.trunk_pitch_rad = -p.angle[j_(Joint::trunk_pitch)];
  t.knee_flexion_right_rad = -p.angle[j_(Joint::r_knee_fe)];
  t.knee_flexion_left_rad = -p.angle[j_(Joint::l_knee_fe)];
  t.hip_abduction_right_rad = p.angle[j_(Joint::r_hip_ab)];
  t.hip_abduction_left_rad = p.angle[j_(Joint::l_hip_ab)];
  // The legs' sideways lean: the hips' midpoint over the ankles' midpoint, left positive.
  if (simulated) {
    const double* hip = engine_.data->xpos + 3 * pelvis_body_;
    const double ankle_y =
        0.5 * (profile_.plates.left_center_m.y + profile_.plates.right_center_m.y);
    t.coronal_rad = std::atan2(hip[1] - ankle_y, hip[2] - segments_.ankle_z);
  } else {
    t.coronal_rad = 0.0;
  }
  t.shoulder_m = p.shoulders;
  t.cop_m = cop_m_;
  t.plates_fz_n = foot_wrench_[kR].fz + foot_wrench_[kL].fz;
  t.walker_force_n = walker_force_;
  t.pull_force_n = pull_force_;
}

}  // namespace stance::sim
