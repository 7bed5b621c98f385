#pragma once
// The frequency response of the feedback filter control/ runs (control/butterworth.hpp: seed
// 002 §III.A's 3rd-order, 10 Hz Butterworth, designed there by the prewarped bilinear
// transform at the control rate). It is measured from that class itself, by its impulse
// response, so the margins are those of the filter in the tick and this room has no second
// Butterworth design: H(e^{j w T}) = sum_n h[n] e^{-j w n T}.
//
// Using the discrete filter's response in a continuous-time loop treats the sampled
// controller as continuous apart from the filter: fine while the loop's crossover (~0.5 Hz
// here) is far below the Nyquist frequency. The sample-and-hold's own lag (about half a
// sample) is not in H: it is part of the loop delay tau (pendulum_loop.hpp).
#include <complex>
#include <vector>

namespace stance::design::delay_margin {

class ButterworthResponse {
 public:
  // Throws std::invalid_argument as control::Butterworth3LowPass does (0 < cutoff < rate/2).
  ButterworthResponse(double cutoff_hz, double sample_rate_hz);

  // H(e^{j w T}) at w in rad/s (0 <= w <= the Nyquist frequency).
  std::complex<double> at(double w_rad_s) const;

  double cutoff_hz() const { return cutoff_hz_; }
  double sample_rate_hz() const { return sample_rate_hz_; }
  double nyquist_rad_s() const;
  std::size_t impulse_response_length() const { return impulse_.size(); }

 private:
  double cutoff_hz_;
  double sample_rate_hz_;
  std::vector<double> impulse_;  // h[0..N-1], run until the tail is below double precision
};

}  // namespace stance::design::delay_margin
