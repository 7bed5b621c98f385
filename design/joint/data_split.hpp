#pragma once
// Seed 000 (000_cc065218b069bf0a.txt §II.D) assigned the postures at random to training (70 %),
// testing (20 %) and validation (10 %). Here the assignment is a seeded Fisher-Yates shuffle
// driven by std::mt19937_64, whose output sequence the C++ standard fixes; the draws use no
// std:: distribution (their algorithms are implementation-defined), so a seed gives the same
// split on every standard library.
#include <cstddef>
#include <cstdint>
#include <random>
#include <vector>

namespace stance::design::joint {

struct DataSplit {
  // Sample indices, each list in increasing order; together a partition of 0 .. N-1.
  std::vector<std::size_t> training, testing, validation;
};

// The smallest data set split_samples accepts: 7 training, 2 testing, 1 validation sample.
inline constexpr std::size_t kMinimumSamples = 10;

// training = round(0.7 N), testing = round(0.2 N), validation = the rest (N = 4672 gives
// 3270 / 934 / 468). Draws from `rng` (advancing it). Throws std::invalid_argument if
// samples < kMinimumSamples.
DataSplit split_samples(std::size_t samples, std::mt19937_64& rng);

// Uniform integer in [0, bound) from raw mt19937_64 draws (rejection, no modulo bias).
std::uint64_t uniform_below(std::mt19937_64& rng, std::uint64_t bound);
// Uniform double in [-1, 1) from the top 53 bits of one draw.
double uniform_symmetric(std::mt19937_64& rng);

}  // namespace stance::design::joint
