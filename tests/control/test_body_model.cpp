// control/body_model: segment parameters and gravity moments for seed 002 §IV's subject
// (002_3be28fffbd852206.txt: 66.7 kg, 1.72 m) against moments worked out by hand from
// de Leva 1996 Table 4's numbers, written out here rather than read from the shared table.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "control/body_model.hpp"

namespace stance::control {
namespace {

constexpr double kM = 66.7, kH = 1.72, g = 9.81;
constexpr double deg(double d) { return d * std::numbers::pi / 180.0; }

// de Leva 1996 Table 4 (males, stature 1741 mm), scaled by hand:
// shank KJC-LMAL 434.0 mm, 4.33 %, COM 44.59 % from the knee;
// thigh HJC-KJC 422.2 mm, 14.16 %, COM 40.95 % from the hip;
// lower trunk OMPH-MIDH 145.7 mm, 11.17 %, COM 61.15 % from OMPH (the lumbar joint).
constexpr double Ls = 434.0 / 1741.0 * kH;  // 0.42877 m
constexpr double ms = 0.0433 * kM;          // 2.8881 kg
constexpr double cs = (1.0 - 0.4459) * Ls;  // 0.23758 m above the ankle
constexpr double Lt = 422.2 / 1741.0 * kH;  // 0.41711 m
constexpr double mt = 0.1416 * kM;          // 9.4447 kg
constexpr double ct = (1.0 - 0.4095) * Lt;  // 0.24630 m above the knee
constexpr double Lp = 145.7 / 1741.0 * kH;  // 0.14394 m
constexpr double mp = 0.1117 * kM;          // 7.4504 kg
constexpr double cp = (1.0 - 0.6115) * Lp;  // 0.05592 m above the hips

// HAT above the lumbar joint: middle trunk (215.5 mm, 16.33 %, COM 45.02 % from XYPH), upper
// trunk (242.1, 15.96 %, 50.66 % from CERV), head (242.9, 6.94 %, 50.02 % from VERT), and two
// arms hanging from the shoulder joint at 0.818 H (Winter): upper arm 281.7 mm, 2.71 %, 57.72 %
// from the shoulder; forearm 268.9, 1.62 %, 45.74 %; hand 86.2, 0.61 %, 79.00 %.
struct Hat {
  double mass, com;
};
Hat hand_hat() {
  const auto L = [](double mm) { return mm / 1741.0 * kH; };
  const double mpt = L(215.5), upt = L(242.1), head = L(242.9);
  const double lumbar_z = 0.039 * kH + Ls + Lt + Lp;  // 1.05690 m
  const double sh = 0.818 * kH - lumbar_z;            // 0.35006 m above the lumbar joint
  const double ua = L(281.7), fa = L(268.9), hn = L(86.2);
  const double m[] = {0.1633 * kM,     0.1596 * kM,     0.0694 * kM,
                      2 * 0.0271 * kM, 2 * 0.0162 * kM, 2 * 0.0061 * kM};
  const double z[] = {
      mpt - 0.4502 * mpt, mpt + upt - 0.5066 * upt, mpt + upt + head - 0.5002 * head,
      sh - 0.5772 * ua,   sh - ua - 0.4574 * fa,    sh - ua - fa - 0.79 * hn};
  double mass = 0, first = 0;
  for (int i = 0; i < 6; ++i) {
    mass += m[i];
    first += m[i] * z[i];
  }
  return {mass, first / mass};  // 32.756 kg, 0.23843 m
}

void expect_rel(double actual, double expected, const char* what) {
  const double tol = 1e-6 * std::max(std::abs(expected), 1e-9);
  EXPECT_NEAR(actual, expected, tol) << what;
}

TEST(BodyModel, SegmentsAreDeLevaScaledToTheSubject) {
  const BodySegments s = body_segments_from(kM, kH);
  const Hat hat = hand_hat();
  expect_rel(s.shank.mass_kg, ms, "shank mass");
  expect_rel(s.shank.length_m, Ls, "shank length");
  expect_rel(s.shank.com_from_lower_m, cs, "shank COM");
  expect_rel(s.thigh.mass_kg, mt, "thigh mass");
  expect_rel(s.thigh.com_from_lower_m, ct, "thigh COM");
  expect_rel(s.pelvis.mass_kg, mp, "pelvis mass");
  expect_rel(s.pelvis.com_from_lower_m, cp, "pelvis COM");
  expect_rel(s.hat.mass_kg, hat.mass, "HAT mass");
  expect_rel(s.hat.com_from_lower_m, hat.com, "HAT COM");
  // de Leva's fractions add to 100 %: the model carries the whole subject.
  EXPECT_NEAR(s.total_mass_kg(), kM, 1e-9);
}

TEST(BodyModel, UprightNeedsNoMomentAnywhere) {
  const BodyModel body(kM, kH);
  for (const double m : body.gravity_moments(JointVector{})) EXPECT_EQ(m, 0.0);
}

// 10 deg of ankle dorsiflexion and 20 deg of knee flexion on both legs, hips and trunk at 0:
// shank tilted 10 deg forward, thigh and pelvis 10 deg back, HAT upright.
TEST(BodyModel, GravityMomentsAtDorsiflexedAnklesAndFlexedKneesMatchTheHandSums) {
  JointVector q{};
  for (const Joint j : {Joint::r_ankle_pf, Joint::l_ankle_pf}) q[joint_index(j)] = -deg(10);
  for (const Joint j : {Joint::r_knee_fe, Joint::l_knee_fe}) q[joint_index(j)] = -deg(20);
  const BodyModel body(kM, kH);
  const JointVector m = body.gravity_moments(q);
  const Hat hat = hand_hat();
  const double ss = std::sin(deg(10)), st = std::sin(deg(-10)), sp = std::sin(deg(-10));
  // Each leg: its shank and thigh plus half the pelvis and HAT, moments about its joints.
  // Hip extension: half the upper body's lead on the hip, (mp cp + mh Lp) sin(-10 deg) / 2 g.
  const double hip = 0.5 * g * (mp * cp * sp + hat.mass * Lp * sp);  // -4.3709 N m
  // Knee extension resists the weights behind the knee: thigh, half pelvis, half HAT.
  const double knee = -g * (mt * ct * st + 0.5 * mp * (Lt * st + cp * sp) +
                            0.5 * hat.mass * (Lt * st + Lp * sp));  // +22.618 N m
  // Ankle plantarflexion: every weight's lead on the ankle.
  const double ankle =
      g * (ms * cs * ss + mt * (Ls * ss + ct * st) + 0.5 * mp * (Ls * ss + Lt * st + cp * sp) +
           0.5 * hat.mass * (Ls * ss + Lt * st + Lp * sp));  // +0.13285 N m
  for (const Joint j : {Joint::r_hip_fe, Joint::l_hip_fe})
    expect_rel(m[joint_index(j)], hip, "hip");
  for (const Joint j : {Joint::r_knee_fe, Joint::l_knee_fe})
    expect_rel(m[joint_index(j)], knee, "knee");
  for (const Joint j : {Joint::r_ankle_pf, Joint::l_ankle_pf})
    expect_rel(m[joint_index(j)], ankle, "ankle");
  EXPECT_NEAR(hip, -4.3709, 1e-4);
  EXPECT_NEAR(knee, 22.6178, 1e-4);
  EXPECT_NEAR(ankle, 0.13285, 1e-5);
  EXPECT_EQ(m[joint_index(Joint::trunk_pitch)], 0.0);
  EXPECT_EQ(m[joint_index(Joint::r_hip_ab)], 0.0);
  EXPECT_EQ(m[joint_index(Joint::l_hip_ab)], 0.0);
}

TEST(BodyModel, AnExtendedTrunkNeedsAFlexionMomentOfTheHatAboutTheLumbarJoint) {
  JointVector q{};
  q[joint_index(Joint::trunk_pitch)] = 0.1;  // HAT 0.1 rad back from vertical
  const Hat hat = hand_hat();
  const JointVector m = BodyModel(kM, kH).gravity_moments(q);
  expect_rel(m[joint_index(Joint::trunk_pitch)], g * hat.mass * hat.com * std::sin(-0.1), "trunk");
  EXPECT_NEAR(m[joint_index(Joint::trunk_pitch)], -7.6491, 1e-4);
  // The HAT behind the hips (pelvis upright) also unloads the hip extensors.
  expect_rel(m[joint_index(Joint::r_hip_fe)], 0.5 * g * hat.mass * hat.com * std::sin(-0.1), "hip");
}

// Frontal sway: both legs straight and tilted 0.05 rad, hips to the right of the ankles.
TEST(BodyModel, FrontalSwayNeedsOpposedHipMomentsFromTheParallelogram) {
  JointVector q{};
  q[joint_index(Joint::l_hip_ab)] = 0.05;
  q[joint_index(Joint::r_hip_ab)] = -0.05;
  const Hat hat = hand_hat();
  // Q = dV/d beta = -g sum over legs (m_leg z_leg + (mp + mh)/2 z_hip) sin(beta).
  const double leg = ms * cs + mt * (Ls + ct);
  const double q_sway = -g * 2.0 * (leg + 0.5 * (mp + hat.mass) * (Ls + Lt)) * std::sin(0.05);
  const JointVector m = BodyModel(kM, kH).gravity_moments(q);
  expect_rel(m[joint_index(Joint::l_hip_ab)], 0.5 * q_sway, "left: adduction");    // -11.7999 N m
  expect_rel(m[joint_index(Joint::r_hip_ab)], -0.5 * q_sway, "right: abduction");  // +11.7999 N m
  EXPECT_NEAR(m[joint_index(Joint::r_hip_ab)], 11.7999, 1e-4);

  // Both hips abducted alike (feet apart) is no mobility with the feet fixed: nothing needed.
  JointVector spread{};
  spread[joint_index(Joint::l_hip_ab)] = spread[joint_index(Joint::r_hip_ab)] = 0.05;
  const JointVector ms_ = BodyModel(kM, kH).gravity_moments(spread);
  EXPECT_NEAR(ms_[joint_index(Joint::l_hip_ab)], 0.0, 1e-12);
  EXPECT_NEAR(ms_[joint_index(Joint::r_hip_ab)], 0.0, 1e-12);
}

TEST(BodyModel, APassiveHipsShareGoesToItsActivePartner) {
  JointVector q{};
  for (const Joint j : {Joint::r_ankle_pf, Joint::l_ankle_pf}) q[joint_index(j)] = -deg(10);
  for (const Joint j : {Joint::r_knee_fe, Joint::l_knee_fe}) q[joint_index(j)] = -deg(20);
  q[joint_index(Joint::l_hip_ab)] = 0.05;
  q[joint_index(Joint::r_hip_ab)] = -0.05;
  const BodyModel body(kM, kH);
  const JointVector all = body.gravity_moments(q);
  // Seed 002 Table 2 Case VI: rA, lA, rK, lK, lH_AA, rH_FE.
  JointMask active{};
  for (const Joint j : {Joint::r_ankle_pf, Joint::l_ankle_pf, Joint::r_knee_fe, Joint::l_knee_fe,
                        Joint::l_hip_ab, Joint::r_hip_fe}) {
    active[joint_index(j)] = true;
  }
  const JointVector on = body.gravity_moments_on(q, active);
  // The right hip holds the whole pelvis in F/E; the left hip makes the whole sway moment
  // M_l - M_r.
  EXPECT_DOUBLE_EQ(on[joint_index(Joint::r_hip_fe)],
                   all[joint_index(Joint::r_hip_fe)] + all[joint_index(Joint::l_hip_fe)]);
  EXPECT_DOUBLE_EQ(on[joint_index(Joint::l_hip_ab)],
                   all[joint_index(Joint::l_hip_ab)] - all[joint_index(Joint::r_hip_ab)]);
  EXPECT_DOUBLE_EQ(on[joint_index(Joint::r_ankle_pf)], all[joint_index(Joint::r_ankle_pf)]);
  EXPECT_DOUBLE_EQ(on[joint_index(Joint::l_knee_fe)], all[joint_index(Joint::l_knee_fe)]);
  for (const Joint j : {Joint::trunk_pitch, Joint::l_hip_fe, Joint::r_hip_ab}) {
    EXPECT_EQ(on[joint_index(j)], 0.0);
  }
}

TEST(BodyModel, RefusesANonPositiveOrNonFiniteSubject) {
  EXPECT_THROW(
      {
        try {
          body_segments_from(0.0, 1.7);
        } catch (const std::invalid_argument& e) {
          EXPECT_NE(std::string(e.what()).find("subject.mass_kg"), std::string::npos);
          throw;
        }
      },
      std::invalid_argument);
  EXPECT_THROW(
      {
        try {
          body_segments_from(70.0, std::nan(""));
        } catch (const std::invalid_argument& e) {
          EXPECT_NE(std::string(e.what()).find("subject.height_m"), std::string::npos);
          throw;
        }
      },
      std::invalid_argument);
}

}  // namespace
}  // namespace stance::control
