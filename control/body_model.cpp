#include "control/body_model.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "core/anthropometric_tables.hpp"
#include "core/units.hpp"

namespace stance::control {

namespace {

namespace a = anthropometry;

double length_of(const a::DeLevaSegment& t, double height_m) {
  return t.length_mm / a::kDeLevaStatureMm * height_m;
}
double mass_of(const a::DeLevaSegment& t, double mass_kg) { return t.mass_pct / 100.0 * mass_kg; }
// de Leva's centre of mass is a fraction of the length from the segment's first landmark.
double com_from_first(const a::DeLevaSegment& t, double height_m) {
  return t.com_pct / 100.0 * length_of(t, height_m);
}

void require_positive(const char* key, double v, const char* unit) {
  if (!std::isfinite(v) || !(v > 0.0)) {
    throw std::invalid_argument(std::string("BodyModel: ") + key + " = " + std::to_string(v) + " " +
                                unit + " must be finite and > 0");
  }
}

}  // namespace

double BodySegments::total_mass_kg() const {
  return 2.0 * (foot.mass_kg + shank.mass_kg + thigh.mass_kg) + pelvis.mass_kg + hat.mass_kg;
}

BodySegments body_segments_from(double mass_kg, double height_m) {
  require_positive("subject.mass_kg", mass_kg, "kg");
  require_positive("subject.height_m", height_m, "m");
  const double M = mass_kg, H = height_m;
  BodySegments s;
  s.mass_kg = M;
  s.height_m = H;
  s.ankle_z_m = a::kAnkleHeightPerStature * H;
  s.hip_separation_m = a::kHipSeparationPerStature * H;

  // Shank KJC-LMAL and thigh HJC-KJC: de Leva measures from the upper joint; the chain here
  // climbs from the lower one.
  s.shank = {mass_of(a::kShank, M), length_of(a::kShank, H),
             length_of(a::kShank, H) - com_from_first(a::kShank, H)};
  s.thigh = {mass_of(a::kThigh, M), length_of(a::kThigh, H),
             length_of(a::kThigh, H) - com_from_first(a::kThigh, H)};
  // Lower trunk OMPH-MIDH: from OMPH (the lumbar joint, above) down to the hips.
  s.pelvis = {mass_of(a::kLowerTrunk, M), length_of(a::kLowerTrunk, H),
              length_of(a::kLowerTrunk, H) - com_from_first(a::kLowerTrunk, H)};
  s.foot = {mass_of(a::kFoot, M), length_of(a::kFoot, H), 0.0};

  // HAT above the lumbar joint (OMPH): middle trunk XYPH-OMPH, upper trunk CERV-XYPH, head
  // VERT-CERV, each measured from its upper landmark; both arms hanging from the shoulder
  // joints (Winter's 0.818 H), as rung 2 composes it (sim/mujoco/segment_parameters.cpp).
  const double mpt = length_of(a::kMiddleTrunk, H), upt = length_of(a::kUpperTrunk, H),
               head = length_of(a::kHead, H);
  const double lumbar_z = s.ankle_z_m + s.shank.length_m + s.thigh.length_m + s.pelvis.length_m;
  const double shoulder = a::kShoulderHeightPerStature * H - lumbar_z;
  const double upper_arm = length_of(a::kUpperArm, H), forearm = length_of(a::kForearm, H);
  struct Part {
    double mass, z;
  };
  const Part parts[] = {
      {mass_of(a::kMiddleTrunk, M), mpt - com_from_first(a::kMiddleTrunk, H)},
      {mass_of(a::kUpperTrunk, M), mpt + upt - com_from_first(a::kUpperTrunk, H)},
      {mass_of(a::kHead, M), mpt + upt + head - com_from_first(a::kHead, H)},
      {2.0 * mass_of(a::kUpperArm, M), shoulder - com_from_first(a::kUpperArm, H)},
      {2.0 * mass_of(a::kForearm, M), shoulder - upper_arm - com_from_first(a::kForearm, H)},
      {2.0 * mass_of(a::kHand, M), shoulder - upper_arm - forearm - com_from_first(a::kHand, H)},
  };
  double hat_mass = 0.0, hat_first_moment = 0.0;
  for (const Part& p : parts) {
    hat_mass += p.mass;
    hat_first_moment += p.mass * p.z;
  }
  s.hat = {hat_mass, 0.0, hat_first_moment / hat_mass};
  return s;
}

JointVector BodyModel::gravity_moments(const JointVector& q) const {
  const double g = kGravity;
  const double half_upper_mass = 0.5 * (s_.pelvis.mass_kg + s_.hat.mass_kg);
  JointVector m{};

  // HAT about the lumbar joint: its absolute forward tilt is -trunk_pitch.
  const double hat_tilt = -q[joint_index(Joint::trunk_pitch)];
  const double hat_dx = s_.hat.com_from_lower_m * std::sin(hat_tilt);  // COM ahead of lumbar
  m[joint_index(Joint::trunk_pitch)] = g * s_.hat.mass_kg * hat_dx;

  struct LegJoints {
    Joint ankle, knee, hip;
  };
  const LegJoints legs[2] = {{Joint::r_ankle_pf, Joint::r_knee_fe, Joint::r_hip_fe},
                             {Joint::l_ankle_pf, Joint::l_knee_fe, Joint::l_hip_fe}};
  double leg_com_height[2]{}, leg_mass = s_.shank.mass_kg + s_.thigh.mass_kg;
  double hip_height[2]{};
  for (int side = 0; side < 2; ++side) {
    const LegJoints& j = legs[side];
    const double shank_tilt = -q[joint_index(j.ankle)];
    const double thigh_tilt = shank_tilt + q[joint_index(j.knee)];
    const double pelvis_tilt = thigh_tilt - q[joint_index(j.hip)];
    // Horizontal positions ahead of this leg's ankle, heights above it.
    const double knee_x = s_.shank.length_m * std::sin(shank_tilt);
    const double hip_x = knee_x + s_.thigh.length_m * std::sin(thigh_tilt);
    const double lumbar_x = hip_x + s_.pelvis.length_m * std::sin(pelvis_tilt);
    const double shank_com_x = s_.shank.com_from_lower_m * std::sin(shank_tilt);
    const double thigh_com_x = knee_x + s_.thigh.com_from_lower_m * std::sin(thigh_tilt);
    const double pelvis_com_x = hip_x + s_.pelvis.com_from_lower_m * std::sin(pelvis_tilt);
    const double hat_com_x = lumbar_x + hat_dx;
    // Half the upper body on each leg, at the upper body's share-weighted COM.
    const double upper_com_x = (s_.pelvis.mass_kg * pelvis_com_x + s_.hat.mass_kg * hat_com_x) /
                               (s_.pelvis.mass_kg + s_.hat.mass_kg);

    // Required muscle moment = sum of the weights above the joint times their lead on it, with
    // the sign of each DOF (derivation: body_model.hpp): ankle pf and hip extension resist a
    // forward lead, knee extension a backward one.
    m[joint_index(j.hip)] = g * half_upper_mass * (upper_com_x - hip_x);
    m[joint_index(j.knee)] =
        -g * (s_.thigh.mass_kg * (thigh_com_x - knee_x) + half_upper_mass * (upper_com_x - knee_x));
    m[joint_index(j.ankle)] = g * (s_.shank.mass_kg * shank_com_x + s_.thigh.mass_kg * thigh_com_x +
                                   half_upper_mass * upper_com_x);

    const double knee_z = s_.shank.length_m * std::cos(shank_tilt);
    hip_height[side] = knee_z + s_.thigh.length_m * std::cos(thigh_tilt);
    leg_com_height[side] =
        (s_.shank.mass_kg * s_.shank.com_from_lower_m * std::cos(shank_tilt) +
         s_.thigh.mass_kg * (knee_z + s_.thigh.com_from_lower_m * std::cos(thigh_tilt))) /
        leg_mass;
  }

  // Frontal sway mode: V = g [sum over legs of m_leg z_leg cos(beta) + m_upper (mean hip
  // height) cos(beta)], so Q = dV/d beta = -g sum (m_leg z_leg + m_upper/2 z_hip) sin(beta).
  const double beta[2] = {-q[joint_index(Joint::r_hip_ab)], q[joint_index(Joint::l_hip_ab)]};
  double q_sway = 0.0;
  for (int side = 0; side < 2; ++side) {
    q_sway -= g * (leg_mass * leg_com_height[side] + half_upper_mass * hip_height[side]) *
              std::sin(beta[side]);
  }
  m[joint_index(Joint::l_hip_ab)] = 0.5 * q_sway;
  m[joint_index(Joint::r_hip_ab)] = -0.5 * q_sway;
  return m;
}

JointVector BodyModel::gravity_moments_on(const JointVector& angle, const JointMask& active) const {
  JointVector m = gravity_moments(angle);
  const auto share = [&](Joint r, Joint l, double sign) {
    // What the pair's mode needs: M_r + M_l for hip F/E (both hold the pelvis in parallel),
    // M_l - M_r for hip Ab/Ad (the sway mode moves them in opposite senses). A lone active
    // partner supplies all of it: its share plus sign x the passive one's.
    const bool ar = active[joint_index(r)], al = active[joint_index(l)];
    if (ar && !al) m[joint_index(r)] += sign * m[joint_index(l)];
    if (al && !ar) m[joint_index(l)] += sign * m[joint_index(r)];
  };
  share(Joint::r_hip_fe, Joint::l_hip_fe, 1.0);
  share(Joint::r_hip_ab, Joint::l_hip_ab, -1.0);
  for (std::size_t i = 0; i < kJointCount; ++i) {
    if (!active[i]) m[i] = 0.0;
  }
  return m;
}

}  // namespace stance::control
