#include "sim/noise.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace stance::sim {

std::uint64_t derive_seed(std::uint64_t seed, std::uint64_t stream) {
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ull * (stream + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

double Rng::uniform01() {
  return static_cast<double>(engine_() >> 11) * 0x1.0p-53;
}

double Rng::uniform_pm_sqrt3() {
  return (2.0 * uniform01() - 1.0) * std::numbers::sqrt3;
}

double Rng::normal() {
  if (have_spare_) {
    have_spare_ = false;
    return spare_;
  }
  // 1 - u keeps the logarithm's argument in (0, 1].
  const double u1 = 1.0 - uniform01();
  const double u2 = uniform01();
  const double radius = std::sqrt(-2.0 * std::log(u1));
  const double angle = 2.0 * std::numbers::pi * u2;
  spare_ = radius * std::sin(angle);
  have_spare_ = true;
  return radius * std::cos(angle);
}

PosturalNoise::PosturalNoise(std::uint64_t seed, double gain, double hold_s, double cutoff_hz)
    : rng_(seed), gain_(gain), hold_s_(hold_s), cutoff_hz_(cutoff_hz), since_draw_s_(hold_s) {
  if (!(hold_s > 0.0) || !(cutoff_hz > 0.0) || !std::isfinite(gain)) {
    throw std::invalid_argument("PosturalNoise: hold time and cutoff must be > 0, gain finite");
  }
}

double PosturalNoise::step(double dt_s) {
  since_draw_s_ += dt_s;
  if (since_draw_s_ >= hold_s_) {
    since_draw_s_ -= hold_s_;
    held_ = rng_.uniform_pm_sqrt3();
  }
  // Exact discretisation of the first-order low-pass (time constant 1 / (2 pi fc)).
  if (dt_s != alpha_dt_s_) {
    alpha_ = 1.0 - std::exp(-2.0 * std::numbers::pi * cutoff_hz_ * dt_s);
    alpha_dt_s_ = dt_s;
  }
  filtered_ += alpha_ * (held_ - filtered_);
  return value();
}

}  // namespace stance::sim
