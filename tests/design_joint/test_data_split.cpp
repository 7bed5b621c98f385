// The 70/20/10 split of seed 000 §II.D: sizes, a partition, determinism for a seed.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>
#include <stdexcept>
#include <string>

#include "design/joint/data_split.hpp"

namespace {

using namespace stance::design::joint;

DataSplit split_with(std::size_t n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  return split_samples(n, rng);
}

TEST(DataSplit, SeventyTwentyTenOfSeed000sPostureCount) {
  const DataSplit s = split_with(4672, 0);
  EXPECT_EQ(s.training.size(), 3270u);
  EXPECT_EQ(s.testing.size(), 934u);
  EXPECT_EQ(s.validation.size(), 468u);
  std::set<std::size_t> all;
  for (const auto* set : {&s.training, &s.testing, &s.validation}) {
    EXPECT_TRUE(std::is_sorted(set->begin(), set->end()));
    all.insert(set->begin(), set->end());
  }
  EXPECT_EQ(all.size(), 4672u) << "the sets overlap";
  EXPECT_EQ(*all.rbegin(), 4671u);
}

TEST(DataSplit, SameSeedSameSplitAnotherSeedAnother) {
  const DataSplit a = split_with(300, 42), b = split_with(300, 42), c = split_with(300, 43);
  EXPECT_EQ(a.training, b.training);
  EXPECT_EQ(a.testing, b.testing);
  EXPECT_EQ(a.validation, b.validation);
  EXPECT_NE(a.training, c.training);
  EXPECT_NE(a.validation, c.validation);
}

TEST(DataSplit, SmallestSetAndRefusal) {
  const DataSplit s = split_with(kMinimumSamples, 1);
  EXPECT_EQ(s.training.size(), 7u);
  EXPECT_EQ(s.testing.size(), 2u);
  EXPECT_EQ(s.validation.size(), 1u);
  try {
    split_with(9, 1);
    FAIL() << "9 samples accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("9 samples"), std::string::npos) << e.what();
  }
}

TEST(DataSplit, UniformBelowStaysInRangeAndReachesEveryValue) {
  std::mt19937_64 rng(5);
  std::set<std::uint64_t> seen;
  for (int k = 0; k < 1000; ++k) {
    const std::uint64_t v = uniform_below(rng, 7);
    ASSERT_LT(v, 7u);
    seen.insert(v);
  }
  EXPECT_EQ(seen.size(), 7u);
}

}  // namespace
