#include "design/delay_margin/butterworth_response.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "control/butterworth.hpp"

namespace stance::design::delay_margin {

ButterworthResponse::ButterworthResponse(double cutoff_hz, double sample_rate_hz)
    : cutoff_hz_(cutoff_hz), sample_rate_hz_(sample_rate_hz) {
  control::Butterworth3LowPass filter(cutoff_hz, sample_rate_hz);  // validates both
  // The poles are inside the unit circle, so h[n] decays geometrically; stop once a whole
  // cutoff period of samples stays below 1e-17 of the peak (the sum's rounding is larger).
  // The cap only matters for ratios far beyond a control loop's (10 Hz at 10 kHz needs ~2e4).
  const std::size_t window = static_cast<std::size_t>(std::ceil(sample_rate_hz / cutoff_hz)) + 1;
  constexpr std::size_t kMaxSamples = 2'000'000;
  double peak = 0.0;
  std::size_t quiet = 0;
  impulse_.reserve(4 * window);
  for (std::size_t n = 0; n < kMaxSamples; ++n) {
    const double h = filter.step(n == 0 ? 1.0 : 0.0);
    impulse_.push_back(h);
    peak = std::max(peak, std::abs(h));
    quiet = std::abs(h) < 1e-17 * peak ? quiet + 1 : 0;
    if (quiet > window) return;
  }
  throw std::invalid_argument("Butterworth response: the impulse response at cutoff " +
                              std::to_string(cutoff_hz) + " Hz, rate " +
                              std::to_string(sample_rate_hz) + " Hz does not decay within " +
                              std::to_string(kMaxSamples) + " samples");
}

std::complex<double> ButterworthResponse::at(double w_rad_s) const {
  const double theta = w_rad_s / sample_rate_hz_;  // rad per sample
  // e^{-j theta n} by recurrence would drift over 10^5 terms; std::polar per term is exact
  // enough and the response is evaluated a few thousand times per analysis.
  std::complex<double> sum = 0.0;
  for (std::size_t n = 0; n < impulse_.size(); ++n) {
    sum += impulse_[n] * std::polar(1.0, -theta * static_cast<double>(n));
  }
  return sum;
}

double ButterworthResponse::nyquist_rad_s() const { return std::numbers::pi * sample_rate_hz_; }

}  // namespace stance::design::delay_margin
