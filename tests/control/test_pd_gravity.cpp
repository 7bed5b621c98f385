// control/pd_gravity: seed 002 (002_3be28fffbd852206.txt) §IV.A's PD + gravity compensation,
// tau = KP (theta_ref - theta) - KD theta_dot + G(theta), KP = 1000, KD = 300 on Table 2's
// Case VI, at a known posture and rates worked out by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "control/pd_gravity.hpp"
#include "joint_test_profiles.hpp"

namespace stance::control {
namespace {

using testing::seed002_subject_profile;

constexpr double deg(double d) { return d * std::numbers::pi / 180.0; }

TEST(PdGravity, DefaultsAreSeed002CaseVIWithKp1000Kd300) {
  const PdGravitySettings s;
  EXPECT_EQ(s.kp_nm_per_rad, 1000.0);
  EXPECT_EQ(s.kd_nm_s_per_rad, 300.0);
  int active = 0;
  for (const bool a : s.active) active += a;
  EXPECT_EQ(active, 6);
  for (const Joint j : {Joint::r_ankle_pf, Joint::l_ankle_pf, Joint::r_knee_fe, Joint::l_knee_fe,
                        Joint::l_hip_ab, Joint::r_hip_fe}) {
    EXPECT_TRUE(s.active[joint_index(j)]);
  }
}

TEST(PdGravity, DesiredMomentsAtAKnownPostureAndRatesAreKpErrorMinusKdRatePlusGravity) {
  const config::Profile p = seed002_subject_profile();
  PdGravity pd(p, PdGravitySettings{});
  JointSample s;
  // 10 deg dorsiflexion, 20 deg knee flexion, frontal sway 0.05 rad, moving.
  s.angle[joint_index(Joint::r_ankle_pf)] = s.angle[joint_index(Joint::l_ankle_pf)] = -deg(10);
  s.angle[joint_index(Joint::r_knee_fe)] = s.angle[joint_index(Joint::l_knee_fe)] = -deg(20);
  s.angle[joint_index(Joint::l_hip_ab)] = 0.05;
  s.angle[joint_index(Joint::r_hip_ab)] = -0.05;
  s.velocity[joint_index(Joint::r_ankle_pf)] = -0.10;
  s.velocity[joint_index(Joint::l_ankle_pf)] = 0.05;
  s.velocity[joint_index(Joint::r_knee_fe)] = 0.20;
  s.velocity[joint_index(Joint::l_hip_ab)] = -0.02;
  s.velocity[joint_index(Joint::r_hip_fe)] = 0.30;
  s.velocity[joint_index(Joint::trunk_pitch)] = 1.0;  // not active: no effect
  JointVector ref{};
  ref[joint_index(Joint::r_hip_fe)] = 0.02;

  // Gravity by hand (test_body_model.cpp's sums for 66.7 kg, 1.72 m, evaluated): ankle
  // +0.132852 N m, knee +22.6178 N m, each hip -4.37087 N m; the sway with these flexed legs: Q =
  // -g sum over legs (m_leg z_leg + (mp + mh)/2 z_hip) sin(0.05), heights from the tilted shank and
  // thigh.
  const double g = 9.81, M = 66.7, H = 1.72;
  const double Ls = 434.0 / 1741.0 * H, Lt = 422.2 / 1741.0 * H;
  const double ms = 0.0433 * M, mt = 0.1416 * M, mp = 0.1117 * M;
  const double cs = 0.5541 * Ls, ct = 0.5905 * Lt;
  const double mh = pd.body().segments().hat.mass_kg;  // 32.756 kg (checked in test_body_model)
  const double c10 = std::cos(deg(10));
  const double z_leg = ms * cs * c10 + mt * (Ls * c10 + ct * c10);
  const double z_hip = Ls * c10 + Lt * c10;
  const double q_sway = -g * 2.0 * (z_leg + 0.5 * (mp + mh) * z_hip) * std::sin(0.05);
  const JointVector all = pd.body().gravity_moments(s.angle);

  const PdGravityOutput& out = pd.compute(ref, s);
  const auto expect = [&](Joint j, double pd_part, double gravity) {
    EXPECT_NEAR(out.pd_nm[joint_index(j)], pd_part, 1e-9 * std::max(1.0, std::abs(pd_part)));
    EXPECT_NEAR(out.gravity_nm[joint_index(j)], gravity, 1e-6 * std::max(1e-3, std::abs(gravity)));
    EXPECT_NEAR(out.desired_nm[joint_index(j)], pd_part + gravity,
                1e-6 * std::abs(pd_part + gravity));
  };
  // Ankles: 1000 x 0.174533 - 300 x rate.
  expect(Joint::r_ankle_pf, 1000.0 * deg(10) - 300.0 * -0.10, 0.132852231638685);
  expect(Joint::l_ankle_pf, 1000.0 * deg(10) - 300.0 * 0.05, 0.132852231638685);
  // Knees: 1000 x 0.349066 - 300 x rate.
  expect(Joint::r_knee_fe, 1000.0 * deg(20) - 300.0 * 0.20, 22.617829254046303);
  expect(Joint::l_knee_fe, 1000.0 * deg(20), 22.617829254046303);
  // Right hip F/E carries both hips' gravity share (left F/E is passive in Case VI).
  expect(Joint::r_hip_fe, 1000.0 * 0.02 - 300.0 * 0.30, 2.0 * -4.370874287473687);
  // Left hip Ab/Ad makes the whole sway moment M_l - M_r = Q (right Ab/Ad is passive).
  expect(Joint::l_hip_ab, 1000.0 * -0.05 - 300.0 * -0.02, q_sway);
  EXPECT_NEAR(out.gravity_nm[joint_index(Joint::l_hip_ab)],
              all[joint_index(Joint::l_hip_ab)] - all[joint_index(Joint::r_hip_ab)], 1e-9);
  for (const Joint j : {Joint::trunk_pitch, Joint::l_hip_fe, Joint::r_hip_ab}) {
    EXPECT_EQ(out.desired_nm[joint_index(j)], 0.0);
  }

  // The allocation the controller hands on stays in every muscle's band.
  ASSERT_NE(out.allocation, nullptr);
  for (std::size_t i = 0; i < p.muscles.size(); ++i) {
    EXPECT_GE(out.allocation->pw_us[i], p.muscles[i].p_norm_us);
    EXPECT_LE(out.allocation->pw_us[i], p.muscles[i].p_max_us);
  }
}

TEST(PdGravity, ANaNAngleLeavesTheDofsItFeedsAtTheirFloor) {
  const config::Profile p = seed002_subject_profile();
  PdGravity pd(p, PdGravitySettings{});
  JointSample s;
  s.angle[joint_index(Joint::r_knee_fe)] = std::nan("");
  const PdGravityOutput& out = pd.compute(JointVector{}, s);
  EXPECT_FALSE(std::isfinite(out.desired_nm[joint_index(Joint::r_knee_fe)]));
  for (std::size_t i = 0; i < p.muscles.size(); ++i) {
    EXPECT_TRUE(std::isfinite(out.allocation->pw_us[i]));
    if (p.muscles[i].name == "r_va") {
      EXPECT_EQ(out.allocation->pw_us[i], p.muscles[i].p_norm_us);
    }
  }
}

TEST(PdGravity, RefusesBadGainsAndAnEmptyActiveSet) {
  const config::Profile p = seed002_subject_profile();
  PdGravitySettings bad;
  bad.kd_nm_s_per_rad = -1.0;
  EXPECT_THROW(PdGravity(p, bad), std::invalid_argument);
  PdGravitySettings none;
  none.active = JointMask{};
  EXPECT_THROW(PdGravity(p, none), std::invalid_argument);
}

}  // namespace
}  // namespace stance::control
