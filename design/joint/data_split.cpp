#include "design/joint/data_split.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

namespace stance::design::joint {

std::uint64_t uniform_below(std::mt19937_64& rng, std::uint64_t bound) {
  // 2^64 mod bound: the draws below it would make the low residues more likely.
  const std::uint64_t threshold = (0 - bound) % bound;
  for (;;) {
    const std::uint64_t r = rng();
    if (r >= threshold) return r % bound;
  }
}

double uniform_symmetric(std::mt19937_64& rng) {
  const double unit = static_cast<double>(rng() >> 11) * 0x1.0p-53;  // [0, 1)
  return 2.0 * unit - 1.0;
}

DataSplit split_samples(std::size_t samples, std::mt19937_64& rng) {
  if (samples < kMinimumSamples) {
    throw std::invalid_argument("the training data holds " + std::to_string(samples) +
                                " samples; the 70/20/10 split needs at least " +
                                std::to_string(kMinimumSamples) + " to give each set a sample");
  }
  std::vector<std::size_t> order(samples);
  std::iota(order.begin(), order.end(), std::size_t{0});
  for (std::size_t i = samples - 1; i > 0; --i) {
    std::swap(order[i], order[uniform_below(rng, i + 1)]);
  }
  const double n = static_cast<double>(samples);
  const auto training = static_cast<std::size_t>(std::lround(0.7 * n));
  const auto testing = static_cast<std::size_t>(std::lround(0.2 * n));
  DataSplit split;
  const auto begin = order.begin();
  split.training.assign(begin, begin + static_cast<std::ptrdiff_t>(training));
  split.testing.assign(begin + static_cast<std::ptrdiff_t>(training),
                       begin + static_cast<std::ptrdiff_t>(training + testing));
  split.validation.assign(begin + static_cast<std::ptrdiff_t>(training + testing), order.end());
  for (auto* set : {&split.training, &split.testing, &split.validation}) {
    std::sort(set->begin(), set->end());
  }
  return split;
}

}  // namespace stance::design::joint
