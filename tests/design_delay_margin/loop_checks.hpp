#pragma once
// What the delay-margin tests check the analysis against, computed another way: the
// characteristic equation's roots through a Pade approximant of the delay (Eigen's polynomial
// solver), the analog Butterworth prototype written from its textbook form, and the delayed
// closed loop simulated in time.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <complex>
#include <deque>
#include <numbers>
#include <optional>
#include <unsupported/Eigen/Polynomials>
#include <vector>

#include "control/butterworth.hpp"

namespace stance::test {

struct Pendulum {
  double m = 76.0, i = 66.0, h = 0.87, g = 9.81, kp = 750.0, kd = 350.0;
  double mgh() const { return m * g * h; }
};

using Poly = std::vector<double>;  // coefficients, increasing powers

inline Poly multiply(const Poly& a, const Poly& b) {
  Poly c(a.size() + b.size() - 1, 0.0);
  for (std::size_t p = 0; p < a.size(); ++p)
    for (std::size_t q = 0; q < b.size(); ++q) c[p + q] += a[p] * b[q];
  return c;
}

inline Poly add(Poly a, const Poly& b) {
  a.resize(std::max(a.size(), b.size()), 0.0);
  for (std::size_t k = 0; k < b.size(); ++k) a[k] += b[k];
  return a;
}

// Denominator of the analog 3rd-order Butterworth (s/wc + 1)(s^2/wc^2 + s/wc + 1).
inline Poly butterworth_denominator(double cutoff_hz) {
  const double wc = 2.0 * std::numbers::pi * cutoff_hz;
  return multiply({1.0, 1.0 / wc}, {1.0, 1.0 / wc, 1.0 / (wc * wc)});
}

inline std::complex<double> analog_butterworth(double w, double cutoff_hz) {
  const std::complex<double> x(0.0, w / (2.0 * std::numbers::pi * cutoff_hz));
  return 1.0 / ((x + 1.0) * (x * x + x + 1.0));
}

// Pade [n/n] of e^{-s tau}: Q(-s tau) / Q(s tau), Q(x) = sum_k (2n-k)! n! / ((2n)! k! (n-k)!) x^k.
inline Poly pade_q(int n, double scale) {
  Poly q(n + 1);
  double c = 1.0;  // k = 0
  for (int k = 0; k <= n; ++k) {
    q[k] = c * std::pow(scale, k);
    c *= static_cast<double>(n - k) / (static_cast<double>(2 * n - k) * (k + 1));
  }
  return q;
}

// Roots of (I s^2 - m g h) D_F(s) Q(s tau) + (KP + KD s) Q(-s tau) = 0.
inline Eigen::VectorXcd characteristic_roots(const Pendulum& p, double tau,
                                             std::optional<double> butterworth_hz, int pade = 8) {
  Poly plant_den = {-p.mgh(), 0.0, p.i};
  if (butterworth_hz) plant_den = multiply(plant_den, butterworth_denominator(*butterworth_hz));
  const Poly lhs = multiply(plant_den, pade_q(pade, tau));
  const Poly rhs = multiply({p.kp, p.kd}, pade_q(pade, -tau));
  const Poly c = add(lhs, rhs);
  Eigen::VectorXd coeffs(c.size());
  for (std::size_t k = 0; k < c.size(); ++k) coeffs[static_cast<Eigen::Index>(k)] = c[k];
  Eigen::PolynomialSolver<double, Eigen::Dynamic> solver(coeffs);
  return solver.roots();
}

inline double rightmost_real_part(const Eigen::VectorXcd& roots) {
  double r = -INFINITY;
  for (Eigen::Index k = 0; k < roots.size(); ++k) r = std::max(r, roots[k].real());
  return r;
}

// The delay at which the rightmost characteristic root reaches the imaginary axis, by
// bisection on [lo, hi] (stable at lo, unstable at hi).
inline double numeric_stability_limit(const Pendulum& p, std::optional<double> butterworth_hz,
                                      double lo, double hi) {
  for (int k = 0; k < 60; ++k) {
    const double mid = 0.5 * (lo + hi);
    (rightmost_real_part(characteristic_roots(p, mid, butterworth_hz)) < 0.0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// The delayed loop in time: I theta'' = m g h theta - T(t - tau). The PD (filtered by
// control/'s Butterworth at `rate_hz` when asked) is sampled at rate_hz and held, or, with no
// rate, evaluated every integration step. Semi-implicit Euler at dt; returns the ratio of
// the largest |theta| over the last fifth of `seconds` to that over the second fifth.
inline double envelope_growth(const Pendulum& p, double tau, double seconds,
                              std::optional<double> rate_hz = std::nullopt,
                              bool butterworth = false, double dt = 1e-4) {
  const std::size_t delay_steps = static_cast<std::size_t>(std::lround(tau / dt));
  const std::size_t hold_steps =
      rate_hz ? static_cast<std::size_t>(std::lround(1.0 / (*rate_hz * dt))) : 1;
  std::optional<control::Butterworth3LowPass> filter;
  if (butterworth) filter.emplace(10.0, *rate_hz);
  std::deque<double> torque(delay_steps, 0.0);   // commands, oldest first
  double theta = 0.01, omega = 0.0, held = 0.0;  // 0.57 deg sway, at rest
  const std::size_t steps = static_cast<std::size_t>(seconds / dt);
  double early = 0.0, late = 0.0;
  for (std::size_t n = 0; n < steps; ++n) {
    if (n % hold_steps == 0) {
      const double pd = p.kp * theta + p.kd * omega;
      held = filter ? filter->step(pd) : pd;
    }
    torque.push_back(held);
    const double applied = torque.front();
    torque.pop_front();
    omega += dt * (p.mgh() * theta - applied) / p.i;
    theta += dt * omega;
    const double t = static_cast<double>(n) * dt;
    if (t >= 0.2 * seconds && t < 0.4 * seconds) early = std::max(early, std::abs(theta));
    if (t >= 0.8 * seconds) late = std::max(late, std::abs(theta));
  }
  return late / early;
}

}  // namespace stance::test
