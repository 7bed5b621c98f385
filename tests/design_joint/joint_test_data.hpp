#pragma once
// Synthetic data sets for the training tests: inputs uniform in [-1, 1] from a seeded
// mt19937_64 (the standard fixes its sequence; no std:: distribution, whose algorithms vary).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <random>

#include "design/joint/data_split.hpp"
#include "design/joint/training_data.hpp"

namespace stance::design::joint::testing {

// A smooth 3 -> 2 mapping a 3-8-2 network can fit closely.
inline TrainingData smooth_mapping(std::size_t samples, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  TrainingData d{Eigen::MatrixXd(3, static_cast<Eigen::Index>(samples)),
                 Eigen::MatrixXd(2, static_cast<Eigen::Index>(samples))};
  for (Eigen::Index s = 0; s < d.inputs.cols(); ++s) {
    for (Eigen::Index i = 0; i < 3; ++i) d.inputs(i, s) = uniform_symmetric(rng);
    const double x = d.inputs(0, s), y = d.inputs(1, s), z = d.inputs(2, s);
    d.targets(0, s) = std::sin(1.5 * x) * std::cos(y) + 0.5 * std::tanh(2.0 * z);
    d.targets(1, s) = std::cos(x + 0.5 * y) - 0.4 * z * z + 0.2 * y;
  }
  return d;
}

// A 1 -> 1 curve buried in noise as large as the signal: a big network overfits it.
inline TrainingData noisy_curve(std::size_t samples, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  TrainingData d{Eigen::MatrixXd(1, static_cast<Eigen::Index>(samples)),
                 Eigen::MatrixXd(1, static_cast<Eigen::Index>(samples))};
  for (Eigen::Index s = 0; s < d.inputs.cols(); ++s) {
    d.inputs(0, s) = uniform_symmetric(rng);
    d.targets(0, s) = std::sin(2.0 * d.inputs(0, s)) + 0.8 * uniform_symmetric(rng);
  }
  return d;
}

}  // namespace stance::design::joint::testing
