// control/ankle_pd: seed 002 (002_3be28fffbd852206.txt) §II.B / §III.A's ankle PD
// (KP = 750 N m/rad, KD = 350 N m s/rad) with and without §III.A's 3rd-order 10 Hz Butterworth
// on the measurement, on a step of the ankle angle.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "control/ankle_pd.hpp"

namespace stance::control {
namespace {

constexpr double kStep = -0.01;  // rad: the body sways into 0.01 rad of dorsiflexion

TEST(AnklePd, DefaultsAreSeed002sGains) {
  const AnklePdSettings s;
  EXPECT_EQ(s.kp_nm_per_rad, 750.0);
  EXPECT_EQ(s.kd_nm_s_per_rad, 350.0);
  EXPECT_FALSE(s.butterworth);
}

TEST(AnklePd, UnfilteredItIsKpErrorMinusKdRateFromTheStepTickOn) {
  AnklePd pd(AnklePdSettings{});
  for (int k = 0; k < 10; ++k) EXPECT_EQ(pd.step(0.0, 0.0, 0.0), 0.0);
  // The step: 750 x 0.01 = 7.5 N m of plantarflexion at once, held.
  for (int k = 0; k < 50; ++k) EXPECT_DOUBLE_EQ(pd.step(0.0, kStep, 0.0), 7.5);
  // Moving further forward at 0.02 rad/s: 350 x 0.02 = 7 N m more.
  EXPECT_DOUBLE_EQ(pd.step(0.0, kStep, -0.02), 7.5 + 7.0);
  // A set-point of its own: e = ref - theta.
  EXPECT_DOUBLE_EQ(pd.step(0.005, kStep, 0.0), 750.0 * 0.015);
}

TEST(AnklePd, FilteredTheStepRisesLikeAThirdOrderButterworthAndSettlesOnTheSameTorque) {
  AnklePdSettings s;
  s.butterworth = true;
  s.rate_hz = 100.0;
  AnklePd pd(s);
  for (int k = 0; k < 10; ++k) EXPECT_DOUBLE_EQ(pd.step(0.0, 0.0, 0.0), 0.0);  // no start-up
  double peak = 0.0, first = 0.0, at_100ms = 0.0, last = 0.0;
  for (int k = 0; k < 100; ++k) {
    last = pd.step(0.0, kStep, 0.0);
    if (k == 0) first = last;
    if (k == 9) at_100ms = last;
    peak = std::max(peak, last);
  }
  // The first filtered tick passes under a fifth of the step (bilinear 3rd order at
  // fc / fs = 0.1), a 10 Hz Butterworth has most of it by 100 ms, and overshoots ~8 %
  // (the analog prototype's 8.15 %), settling on the unfiltered 7.5 N m.
  EXPECT_GT(first, 0.0);
  EXPECT_LT(first, 0.2 * 7.5);
  EXPECT_GT(at_100ms, 0.9 * 7.5);
  EXPECT_GT(peak, 1.05 * 7.5);
  EXPECT_LT(peak, 1.11 * 7.5);
  EXPECT_NEAR(last, 7.5, 1e-3 * 7.5);
  EXPECT_NEAR(pd.feedback_angle_rad(), kStep, 1e-3 * 0.01);
}

TEST(AnklePd, LimitsTheTorqueAndIgnoresNonFiniteInput) {
  AnklePdSettings s;
  s.max_torque_nm = 52.0;  // seed 002 §III.A: 26 N m per leg
  AnklePd pd(s);
  EXPECT_EQ(pd.step(0.0, -0.2, 0.0), 52.0);
  EXPECT_EQ(pd.step(0.0, 0.2, 0.0), -52.0);
  EXPECT_EQ(pd.step(0.0, std::nan(""), 0.0), 0.0);
  AnklePdSettings bad;
  bad.kp_nm_per_rad = -750.0;
  EXPECT_THROW(AnklePd{bad}, std::invalid_argument);
  AnklePdSettings fast_filter;
  fast_filter.butterworth = true;
  fast_filter.rate_hz = 15.0;  // 10 Hz is above Nyquist
  EXPECT_THROW(AnklePd{fast_filter}, std::invalid_argument);
}

}  // namespace
}  // namespace stance::control
