#pragma once
// How much loop delay seed 002's PD-controlled pendulum takes (002_3be28fffbd852206.txt §II):
// the Nyquist limit, the phase margin at the seed's 135 ms, and the largest delay that keeps
// §II.A's robustness rule (a phase margin of at least 20 deg).
//
// Why these formulas. The delay has unit gain, so the gain-crossover frequencies w_i, where
// |L(j w)| = 1, do not depend on tau; it only rotates L(j w_i) by -w_i tau. The closed loop
// 1 + L = 0 is a retarded delay equation (the delayed term holds theta and theta', not
// theta''), whose roots move continuously with tau; they can enter the right half-plane only
// through the imaginary axis, which a root s = j w reaches exactly when |L(j w)| = 1 and
// arg L(j w) = -pi (mod 2 pi). So if the loop is stable at tau = 0 (checked by Nyquist: the
// plant has one right-half-plane pole, so 1 + L must turn once counter-clockwise round 0),
// it stays stable on [0, tau_max) with
//   tau_max = min_i  phi_i / w_i,     phi_i = pi + arg L(j w_i) at tau = 0, taken in (0, 2 pi],
// and the phase margin at delay tau is min_i (phi_i - w_i tau), wrapped to (-180, 180] deg.
// The low-frequency gain margin 20 log10(m g h / KP) is §II.A's gain-margin rule (at w = 0
// L = -KP/(m g h) whatever tau: the gain may fall that far before the pendulum tips).
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "design/delay_margin/pendulum_loop.hpp"

namespace stance::design::delay_margin {

// A loop the analysis cannot give a delay margin for; what() says why in terms of the loop.
class LoopNotAnalysable : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

struct GainCrossover {
  double frequency_rad_s = 0;
  double phase_margin_rad = 0;  // at zero delay, pi + arg L(j w), in (-pi, pi]
};

struct DelayMargins {
  std::vector<GainCrossover> crossovers;  // ascending frequency
  double gain_margin_db = 0;              // 20 log10(1 / |L(0)|); negative: gain may fall
  double largest_stable_delay_s = 0;
  // The phase-margin rule: none when the margin is below it already at zero delay.
  double required_phase_margin_deg = 20.0;
  std::optional<double> largest_delay_with_required_margin_s;

  // The phase margin at loop delay `delay_s`, in degrees (negative past the Nyquist limit).
  double phase_margin_deg(double delay_s) const;
};

// Number of closed-loop roots in the right half-plane at zero delay, by the Nyquist
// criterion (the net turning of 1 + L(j w) over w in [0, inf)). Throws LoopNotAnalysable when
// the loop passes through -1 (a root on the imaginary axis) or the filter's rate is too low
// for |L| to have died out below its Nyquist frequency.
int unstable_roots_at_zero_delay(const PendulumLoop& loop);

// Throws LoopNotAnalysable, naming the reason, when the loop is unstable at zero delay or
// has no gain crossover.
DelayMargins analyse_delay_margins(const PendulumLoop& loop,
                                   double required_phase_margin_deg = 20.0);

}  // namespace stance::design::delay_margin
