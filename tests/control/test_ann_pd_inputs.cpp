// Seed 000 eq 4 (control/ann_pd_inputs.hpp) against hand numbers, and the sign convention:
// input_i = Kp_i (theta_R_i - theta_i) + Kd_i (0 - theta_dot_i).
#include <gtest/gtest.h>

#include "control/ann_pd_inputs.hpp"

namespace stance::control {
namespace {

TEST(AnnPdInputs, EqFourAgainstHandNumbers) {
  // clang-format off
  // Binary-exact numbers, so every expected value below is exact.
  JointSample s;
  const JointVector setpoint{0.0, 0.05, 0.05, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  s.angle    = {0.25, -0.125, 0.5, -0.25, 0.0, 0.125, 0.75, -0.5, 0.0625};
  s.velocity = {0.5, 0.25, -1.0, 0.0, 2.0, -0.5, 0.125, 1.0, -0.25};
  AnnPdGains g;
  g.kp = {2.0, 4.0, 1.0, 0.0, 20.0, 8.0, 0.5, 3.0, 16.0};
  g.kd = {1.0, 0.5, 2.0, 0.0, 0.25, 0.0, 4.0, 1.5, 2.0};
  // DOF: Kp (theta_R - theta)            + Kd (0 - theta_dot)
  const JointVector expected{
      2.0 * (0.0 - 0.25)     + 1.0 * -0.5,     // trunk pitch: -0.5 - 0.5 = -1
      4.0 * (0.05 + 0.125)   + 0.5 * -0.25,    // r ankle: 0.7 - 0.125 = 0.575
      1.0 * (0.05 - 0.5)     + 2.0 * 1.0,      // l ankle: -0.45 + 2 = 1.55
      0.0,                                     // r knee: zero gains (seed 000's optimum)
      20.0 * (0.0 - 0.0)     + 0.25 * -2.0,    // l knee: -0.5
      8.0 * (0.0 - 0.125)    + 0.0,            // r hip FE: -1
      0.5 * (0.0 - 0.75)     + 4.0 * -0.125,   // l hip FE: -0.375 - 0.5 = -0.875
      3.0 * (0.0 + 0.5)      + 1.5 * -1.0,     // r hip AbAd: 1.5 - 1.5 = 0
      16.0 * (0.0 - 0.0625)  + 2.0 * 0.25};    // l hip AbAd: -1 + 0.5 = -0.5
  // clang-format on
  const JointVector in = ann_pd_inputs(s, setpoint, g);
  EXPECT_DOUBLE_EQ(in[0], -1.0);
  EXPECT_DOUBLE_EQ(in[1], 0.575);
  EXPECT_DOUBLE_EQ(in[2], 1.55);
  EXPECT_EQ(in[3], 0.0);
  EXPECT_EQ(in[4], -0.5);
  EXPECT_EQ(in[5], -1.0);
  EXPECT_EQ(in[6], -0.875);
  EXPECT_EQ(in[7], 0.0);
  EXPECT_EQ(in[8], -0.5);
  for (std::size_t i = 0; i < kJointCount; ++i) EXPECT_DOUBLE_EQ(in[i], expected[i]) << "DOF " << i;
}

TEST(AnnPdInputs, ErrorIsSetpointMinusMeasuredAndMotionAwayIsOpposed) {
  // Seed 000 §II.B: delta theta_R = theta_R - theta. A joint past its setpoint and still
  // moving further (theta > theta_R, theta_dot > 0) gives a negative input from both terms.
  JointSample s;
  const JointVector setpoint{};
  s.angle[static_cast<std::size_t>(Joint::r_ankle_pf)] = 0.1;
  s.velocity[static_cast<std::size_t>(Joint::r_ankle_pf)] = 0.2;
  AnnPdGains g;
  g.kp.fill(1.0);
  g.kd.fill(1.0);
  const JointVector err = joint_angle_errors(s, setpoint);
  EXPECT_EQ(err[static_cast<std::size_t>(Joint::r_ankle_pf)], -0.1);
  const JointVector in = ann_pd_inputs(s, setpoint, g);
  EXPECT_NEAR(in[static_cast<std::size_t>(Joint::r_ankle_pf)], -0.3, 1e-15);
  for (std::size_t i = 0; i < kJointCount; ++i) {
    if (i != static_cast<std::size_t>(Joint::r_ankle_pf)) { EXPECT_EQ(in[i], 0.0) << "DOF " << i; }
  }
}

}  // namespace
}  // namespace stance::control
