// The delay margins of seed 002's pendulum (design/delay_margin/) against computations that
// share none of its code: the closed form of the unfiltered loop, the characteristic
// equation's roots (Pade + Eigen), the analog Butterworth, and the loop simulated in time.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "design/delay_margin/delay_margin.hpp"
#include "tests/design_delay_margin/loop_checks.hpp"

namespace {

using namespace stance::design::delay_margin;
using stance::test::Pendulum;

constexpr double kDeg = 180.0 / std::numbers::pi;
constexpr double kTwoMs = 0.002;  // issue 14's bound on the delays
constexpr double kHalfDeg = 0.5;  // and ours on the phase margin

PendulumLoop seed_loop(std::optional<double> butterworth_rate_hz = std::nullopt,
                       PdGains gains = {}) {
  std::optional<ButterworthResponse> f;
  if (butterworth_rate_hz) f.emplace(10.0, *butterworth_rate_hz);
  return PendulumLoop(PendulumParameters{}, gains, f);
}

// The unfiltered loop by hand: |L(j w)| = 1 is a quadratic in w^2,
//   I^2 w^4 + (2 I m g h - KD^2) w^2 + (m g h)^2 - KP^2 = 0,
// and arg L = -180 deg + atan(KD w / KP), so the phase margin is atan(KD w_c / KP).
struct HandMargins {
  double wc, pm0;
};
HandMargins by_hand(const Pendulum& p) {
  const double a = p.i * p.i, b = 2.0 * p.i * p.mgh() - p.kd * p.kd,
               c = p.mgh() * p.mgh() - p.kp * p.kp;
  const double x = (-b + std::sqrt(b * b - 4.0 * a * c)) / (2.0 * a);
  const double wc = std::sqrt(x);
  return {wc, std::atan(p.kd * wc / p.kp)};
}

TEST(DelayMargin, UnfilteredSeedLoopMatchesTheClosedForm) {
  const Pendulum p;
  const HandMargins hand = by_hand(p);
  const DelayMargins m = analyse_delay_margins(seed_loop());
  ASSERT_EQ(m.crossovers.size(), 1u);
  EXPECT_NEAR(m.crossovers[0].frequency_rad_s, hand.wc, 1e-9);
  EXPECT_NEAR(m.crossovers[0].phase_margin_rad, hand.pm0, 1e-9);
  EXPECT_NEAR(m.largest_stable_delay_s, hand.pm0 / hand.wc, kTwoMs);
  EXPECT_NEAR(m.phase_margin_deg(0.135), (hand.pm0 - hand.wc * 0.135) * kDeg, kHalfDeg);
  ASSERT_TRUE(m.largest_delay_with_required_margin_s.has_value());
  EXPECT_NEAR(*m.largest_delay_with_required_margin_s, (hand.pm0 - 20.0 / kDeg) / hand.wc, kTwoMs);
  // Issue 14's hand estimate, "about 0.30 s"; and seed 002's 135 ms keeps > 20 deg.
  EXPECT_NEAR(m.largest_stable_delay_s, 0.30, 0.005);
  EXPECT_GT(m.phase_margin_deg(0.135), 20.0);
  // Seed 002 §II.A's gain margin, 20 log10(m g h / KP), is delay-free.
  EXPECT_NEAR(m.gain_margin_db, 20.0 * std::log10(p.mgh() / p.kp), 1e-12);
  // At the Nyquist limit the margin is used up, and past it negative.
  EXPECT_NEAR(m.phase_margin_deg(m.largest_stable_delay_s), 0.0, 1e-9);
  EXPECT_LT(m.phase_margin_deg(m.largest_stable_delay_s + 0.01), 0.0);
}

TEST(DelayMargin, NyquistLimitIsWhereACharacteristicRootCrossesTheAxis) {
  const Pendulum p;
  const double numeric = stance::test::numeric_stability_limit(p, std::nullopt, 0.1, 0.5);
  const DelayMargins m = analyse_delay_margins(seed_loop());
  EXPECT_NEAR(m.largest_stable_delay_s, numeric, kTwoMs);
  // The root on the axis there oscillates at the gain-crossover frequency.
  const Eigen::VectorXcd roots = stance::test::characteristic_roots(p, numeric, std::nullopt);
  double closest = INFINITY;
  for (Eigen::Index k = 0; k < roots.size(); ++k) {
    closest = std::min(
        closest, std::abs(roots[k] - std::complex<double>(0.0, m.crossovers[0].frequency_rad_s)));
  }
  EXPECT_LT(closest, 1e-3);
  // And for other gains of seed 002's Fig. 2 pool (KP/KD 1.45 to 3.83).
  for (const auto& [kp, kd] :
       {std::pair{700.0, 480.0}, std::pair{1000.0, 300.0}, std::pair{1200.0, 500.0}}) {
    Pendulum q;
    q.kp = kp;
    q.kd = kd;
    const DelayMargins mq = analyse_delay_margins(seed_loop(std::nullopt, {kp, kd}));
    EXPECT_NEAR(mq.largest_stable_delay_s,
                stance::test::numeric_stability_limit(q, std::nullopt, 0.01, 0.8), kTwoMs)
        << kp << " " << kd;
    EXPECT_NEAR(mq.largest_stable_delay_s, by_hand(q).pm0 / by_hand(q).wc, 1e-9) << kp << " " << kd;
  }
}

TEST(DelayMargin, DelayedLoopDecaysJustBelowTheLimitAndGrowsJustAbove) {
  const Pendulum p;
  const double limit = analyse_delay_margins(seed_loop()).largest_stable_delay_s;
  // Within issue 14's 2 ms either side (the sway halves / doubles over 36 s there).
  EXPECT_LT(stance::test::envelope_growth(p, limit - kTwoMs, 60.0), 0.8);
  EXPECT_GT(stance::test::envelope_growth(p, limit + kTwoMs, 60.0), 1.25);
}

TEST(DelayMargin, ButterworthResponseIsControlsFilterAtEveryFrequency) {
  // control/'s prewarped bilinear design maps w to the analog prototype's
  // wc tan(w T / 2) / tan(pi fc / fs): its response there is the analog one, exactly.
  for (const double fs : {100.0, 1000.0}) {
    const ButterworthResponse f(10.0, fs);
    for (const double w : {0.0, 0.5, 3.367, 20.0, 62.83, 200.0}) {
      if (w >= f.nyquist_rad_s()) continue;
      const double warped = 2.0 * std::numbers::pi * 10.0 * std::tan(w / (2.0 * fs)) /
                            std::tan(std::numbers::pi * 10.0 / fs);
      const std::complex<double> expected = stance::test::analog_butterworth(warped, 10.0);
      EXPECT_NEAR(std::abs(f.at(w) - expected), 0.0, 1e-12) << fs << " Hz, w " << w;
    }
  }
}

TEST(DelayMargin, ButterworthCostsAboutThirtyMillisecondsOfDelay) {
  const Pendulum p;
  // Against the analog prototype's characteristic roots: at 1 kHz the digital filter is the
  // analog one to well within the bound; at the profiles' 100 Hz its warped phase still is.
  const double analog = stance::test::numeric_stability_limit(p, 10.0, 0.1, 0.5);
  for (const double fs : {1000.0, 100.0}) {
    const DelayMargins m = analyse_delay_margins(seed_loop(fs));
    ASSERT_EQ(m.crossovers.size(), 1u);
    EXPECT_NEAR(m.largest_stable_delay_s, analog, kTwoMs) << fs;
    // Issue 14's "0.27 s with it, by hand".
    EXPECT_NEAR(m.largest_stable_delay_s, 0.27, 0.005) << fs;
    // The filter leaves |L| (so the crossover) and adds its phase lag at the crossover.
    const double wc = m.crossovers[0].frequency_rad_s;
    const double lag = -std::arg(stance::test::analog_butterworth(wc, 10.0));
    EXPECT_NEAR(wc, by_hand(p).wc, 1e-3) << fs;
    EXPECT_NEAR(m.phase_margin_deg(0.135), (by_hand(p).pm0 - lag - wc * 0.135) * kDeg, kHalfDeg)
        << fs;
    ASSERT_TRUE(m.largest_delay_with_required_margin_s.has_value());
    EXPECT_NEAR(*m.largest_delay_with_required_margin_s,
                m.largest_stable_delay_s - (20.0 / kDeg) / wc, 1e-9)
        << fs;
    EXPECT_NEAR(*m.largest_delay_with_required_margin_s, (by_hand(p).pm0 - lag - 20.0 / kDeg) / wc,
                kTwoMs)
        << fs;
  }
}

TEST(DelayMargin, FilteredLoopSampledAsControlRunsItDecaysBelowAndGrowsAbove) {
  // control/'s filter in the loop at 100 Hz, held between samples: the hold adds half a
  // sample to the delay (butterworth_response.hpp), so the loop's own delay limit is
  // tau_max - T/2.
  const Pendulum p;
  const double fs = 100.0;
  const double limit = analyse_delay_margins(seed_loop(fs)).largest_stable_delay_s - 0.5 / fs;
  EXPECT_LT(stance::test::envelope_growth(p, limit - kTwoMs, 60.0, fs, true), 0.8);
  EXPECT_GT(stance::test::envelope_growth(p, limit + kTwoMs, 60.0, fs, true), 1.25);
}

TEST(DelayMargin, ZeroDelayStabilityIsNyquistsCount) {
  // Unfiltered: Routh on I s^2 + KD s + (KP - m g h) says stable iff KP > m g h (KD > 0).
  const double mgh = PendulumParameters{}.gravity_stiffness_n_m_per_rad();
  EXPECT_EQ(unstable_roots_at_zero_delay(seed_loop(std::nullopt, {750, 350})), 0);
  EXPECT_EQ(unstable_roots_at_zero_delay(seed_loop(std::nullopt, {0.9 * mgh, 350})), 1);
  // Filtered: against the roots of (I s^2 - m g h) D_F(s) + KP + KD s.
  for (const auto& [kp, kd] : {std::pair{750.0, 350.0}, std::pair{600.0, 350.0},
                               std::pair{3000.0, 20.0}, std::pair{20000.0, 50.0}}) {
    Pendulum q;
    q.kp = kp;
    q.kd = kd;
    const Eigen::VectorXcd roots = stance::test::characteristic_roots(q, 0.0, 10.0, 0);
    int rhp = 0;
    for (Eigen::Index k = 0; k < roots.size(); ++k) rhp += roots[k].real() > 0.0 ? 1 : 0;
    EXPECT_EQ(unstable_roots_at_zero_delay(seed_loop(1000.0, {kp, kd})), rhp) << kp << " " << kd;
  }
}

TEST(DelayMargin, LoopsWithoutAMarginAreRefusedWithTheReason) {
  const double mgh = PendulumParameters{}.gravity_stiffness_n_m_per_rad();
  try {
    analyse_delay_margins(seed_loop(std::nullopt, {0.5 * mgh, 10.0}));
    FAIL() << "no crossover accepted";
  } catch (const LoopNotAnalysable& e) {
    EXPECT_NE(std::string(e.what()).find("no gain crossover"), std::string::npos) << e.what();
  }
  try {
    analyse_delay_margins(seed_loop(std::nullopt, {0.9 * mgh, 800.0}));  // |L| > 1 mid-band
    FAIL() << "unstable loop accepted";
  } catch (const LoopNotAnalysable& e) {
    EXPECT_NE(std::string(e.what()).find("unstable at zero delay"), std::string::npos) << e.what();
  }
  // A margin below the rule already at zero delay: the loop is analysed, the rule has no delay.
  const DelayMargins thin = analyse_delay_margins(seed_loop(std::nullopt, {1500.0, 80.0}));
  ASSERT_EQ(thin.crossovers.size(), 1u);
  EXPECT_LT(thin.crossovers[0].phase_margin_rad * kDeg, 20.0);
  EXPECT_FALSE(thin.largest_delay_with_required_margin_s.has_value());
  EXPECT_GT(thin.largest_stable_delay_s, 0.0);
}

}  // namespace
