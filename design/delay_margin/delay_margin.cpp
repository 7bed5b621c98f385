#include "design/delay_margin/delay_margin.hpp"

#include <boost/math/tools/roots.hpp>  // TOMS 748; Boost comes with libpagmo-dev
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>

namespace stance::design::delay_margin {
namespace {

constexpr double kPi = std::numbers::pi;

// Wraps an angle into (-pi, pi].
double wrap_pi(double a) {
  a = std::fmod(a + kPi, 2.0 * kPi);
  if (a <= 0.0) a += 2.0 * kPi;
  return a - kPi;
}

// Where the analysis looks: up to where |L| < 1 for certain (pendulum_loop.hpp), or the
// filter's Nyquist frequency, whichever is lower.
double crossover_search_top(const PendulumLoop& loop) {
  const double top = 2.0 * loop.gain_below_one_beyond_rad_s();
  if (const auto nyquist = loop.highest_frequency_rad_s()) {
    if (top >= *nyquist) {
      throw LoopNotAnalysable(fmt::format(
          "the loop's gain may exceed 1 up to {:.4g} rad/s, beyond the filter's Nyquist "
          "frequency {:.4g} rad/s: the sample rate is too low to treat the controller as "
          "continuous",
          top, *nyquist));
    }
  }
  return top;
}

std::vector<GainCrossover> gain_crossovers(const PendulumLoop& loop) {
  const double top = crossover_search_top(loop);
  // |L| - 1 on a logarithmic grid from 1e-6 of the top; each sign change is one crossover,
  // bracketed and then solved by TOMS 748. Two crossovers closer than one grid step (a
  // tangency) would be missed; the PD loop's |L| is unimodal, so there is at most one here.
  const auto excess = [&](double w) { return std::abs(loop.open_loop(w)) - 1.0; };
  constexpr int kGrid = 4000;
  const double bottom = 1e-6 * top;
  std::vector<GainCrossover> out;
  double w_prev = 0.0;  // |L(0)| itself: a crossover may lie below the grid's first point
  double e_prev = excess(0.0);
  for (int k = 0; k <= kGrid; ++k) {
    const double w = bottom * std::pow(top / bottom, static_cast<double>(k) / kGrid);
    const double e = excess(w);
    if (e == 0.0 || (e_prev > 0.0) != (e > 0.0)) {
      double wc = w;
      if (e != 0.0) {
        std::uintmax_t iterations = 200;
        const auto [lo, hi] = boost::math::tools::toms748_solve(
            excess, w_prev, w, e_prev, e, boost::math::tools::eps_tolerance<double>(52),
            iterations);
        wc = 0.5 * (lo + hi);
      }
      out.push_back({wc, wrap_pi(kPi + std::arg(loop.open_loop(wc)))});
    }
    w_prev = w;
    e_prev = e;
  }
  return out;
}

}  // namespace

int unstable_roots_at_zero_delay(const PendulumLoop& loop) {
  // Nyquist with P = 1 open-loop pole in the right half-plane: Z = P - N, N the
  // counter-clockwise turns of 1 + L(j w) round 0 for w over the whole axis, that is
  // (by symmetry) its net angle over [0, inf) divided by pi. The angle is unwrapped on a fine
  // logarithmic grid (the delay-free L turns slowly) until |L| has died out.
  const PdGains& g = loop.gains();
  const double i = loop.pendulum().inertia_kg_m2;
  const double mgh = loop.pendulum().gravity_stiffness_n_m_per_rad();
  // |L| < ~1e-4 beyond: |C| / (I w^2 - m g h) with |F| <= 1.
  double end =
      std::max({1e4 * g.kd_n_m_s_per_rad / i, std::sqrt(1e4 * (g.kp_n_m_per_rad + mgh) / i),
                10.0 * loop.gain_below_one_beyond_rad_s()});
  if (const auto nyquist = loop.highest_frequency_rad_s()) end = std::min(end, *nyquist);
  const std::complex<double> at_end = 1.0 + loop.open_loop(end);
  if (std::abs(at_end - 1.0) > 0.05) {
    throw LoopNotAnalysable(fmt::format(
        "|L| is still {:.3g} at {:.4g} rad/s, the highest frequency the model holds at: the "
        "sample rate is too low for this loop",
        std::abs(at_end - 1.0), end));
  }
  constexpr int kGrid = 5000;
  const double bottom = 1e-6 * loop.gain_below_one_beyond_rad_s();
  double angle = std::arg(1.0 + loop.open_loop(0.0));
  double previous = angle;
  double closest = std::abs(1.0 + loop.open_loop(0.0));
  for (int k = 0; k <= kGrid; ++k) {
    const double w = bottom * std::pow(end / bottom, static_cast<double>(k) / kGrid);
    const std::complex<double> d = 1.0 + loop.open_loop(w);
    closest = std::min(closest, std::abs(d));
    const double a = std::arg(d);
    angle += wrap_pi(a - previous);
    previous = a;
  }
  // The curve ends near 1 (angle 0 mod 2 pi); whatever angle it still has is < asin(0.05).
  angle -= std::arg(at_end);
  const double start = std::arg(1.0 + loop.open_loop(0.0));
  const double turns = (angle - start) / kPi;
  if (closest < 1e-9 || std::abs(turns - std::round(turns)) > 0.1) {
    throw LoopNotAnalysable(
        "the loop passes through -1 at zero delay (a closed-loop root on the imaginary axis)");
  }
  return 1 - static_cast<int>(std::lround(turns));
}

double DelayMargins::phase_margin_deg(double delay_s) const {
  double worst = kPi;
  for (const GainCrossover& c : crossovers) {
    worst = std::min(worst, wrap_pi(c.phase_margin_rad - c.frequency_rad_s * delay_s));
  }
  return worst * 180.0 / kPi;
}

DelayMargins analyse_delay_margins(const PendulumLoop& loop, double required_phase_margin_deg) {
  DelayMargins m;
  m.required_phase_margin_deg = required_phase_margin_deg;
  m.crossovers = gain_crossovers(loop);
  if (m.crossovers.empty()) {
    throw LoopNotAnalysable(fmt::format(
        "the loop has no gain crossover: |L(j w)| < 1 at every frequency (|L(0)| = KP / (m g h) "
        "= {:.4g}), so no delay margin exists and the pendulum falls at zero delay",
        std::abs(loop.open_loop(0.0))));
  }
  const int unstable = unstable_roots_at_zero_delay(loop);
  if (unstable != 0) {
    throw LoopNotAnalysable(fmt::format(
        "the loop is unstable at zero delay ({} closed-loop root{} in the right half-plane by "
        "Nyquist; static stability needs KP > m g h = {:.4g} N m/rad)",
        unstable, unstable == 1 ? "" : "s", loop.pendulum().gravity_stiffness_n_m_per_rad()));
  }
  m.gain_margin_db = -20.0 * std::log10(std::abs(loop.open_loop(0.0)));
  m.largest_stable_delay_s = INFINITY;
  const double required = required_phase_margin_deg * kPi / 180.0;
  double with_margin = INFINITY;
  bool margin_met_at_zero = true;
  for (const GainCrossover& c : m.crossovers) {
    // The phase still to be used up at this crossover, in (0, 2 pi].
    const double to_use =
        c.phase_margin_rad > 0.0 ? c.phase_margin_rad : c.phase_margin_rad + 2.0 * kPi;
    m.largest_stable_delay_s = std::min(m.largest_stable_delay_s, to_use / c.frequency_rad_s);
    if (c.phase_margin_rad < required) margin_met_at_zero = false;
    with_margin = std::min(with_margin, (c.phase_margin_rad - required) / c.frequency_rad_s);
  }
  if (margin_met_at_zero) m.largest_delay_with_required_margin_s = with_margin;
  return m;
}

}  // namespace stance::design::delay_margin
