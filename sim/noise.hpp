#pragma once
// Seeded randomness for the simulated subject. Same seed -> the same trace, bit for bit, on
// every platform: std::mt19937_64 is fully specified by the standard, but the std::*
// distributions are not (libstdc++ and libc++ give different numbers), so uniform and normal
// variates are made here from the raw 64-bit words (53-bit mantissa, Box-Muller).
#include <cstdint>
#include <random>

namespace stance::sim {

// SplitMix64 (Steele, Lea & Flood 2014): derives independent stream seeds from one seed, so
// reading a sensor more or less often never changes the physics noise.
std::uint64_t derive_seed(std::uint64_t seed, std::uint64_t stream);

class Rng {
 public:
  explicit Rng(std::uint64_t seed) : engine_(seed) {}
  double uniform01();         // [0, 1), 53 random bits
  double uniform_pm_sqrt3();  // zero mean, unit variance, uniform on [-sqrt 3, sqrt 3)
  double normal();            // standard normal, Box-Muller (both values used)

 private:
  std::mt19937_64 engine_;
  bool have_spare_ = false;
  double spare_ = 0.0;
};

// Internal postural disturbance of seed 002 (002_3be28fffbd852206.txt, §II "random
// disturbance torque T_d ... low-pass filtered, uniform random number with zero mean and
// unity variance ... generated with a sample time of 0.1 s and filtered by a first-order
// filter with a cutoff frequency of 5 Hz"; its maximum was about +-2 N*m at the ankle).
// The output is in units of `gain` (N*m for a torque).
class PosturalNoise {
 public:
  PosturalNoise(std::uint64_t seed, double gain, double hold_s = 0.1, double cutoff_hz = 5.0);
  double step(double dt_s);  // advance by dt and return the filtered value
  double value() const { return filtered_ * gain_; }

 private:
  Rng rng_;
  double gain_;
  double hold_s_;
  double cutoff_hz_;
  double since_draw_s_;
  double held_ = 0.0;
  double filtered_ = 0.0;
  // The low pass's factor for the last dt (the physics step is fixed: computed once).
  double alpha_dt_s_ = -1.0;
  double alpha_ = 0.0;
};

}  // namespace stance::sim
