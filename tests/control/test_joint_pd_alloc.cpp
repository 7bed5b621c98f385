// PdGravity::compute and AnklePd::step must not allocate after construction (they run on the
// control thread every tick). allocation_counter.cpp counts them.
#include <gtest/gtest.h>

#include <cmath>

#include "allocation_counter.hpp"
#include "control/ankle_pd.hpp"
#include "control/pd_gravity.hpp"
#include "joint_test_profiles.hpp"

namespace stance::control {
namespace {

TEST(JointFeedbackAllocation, PdGravityComputeIsAllocationFree) {
  PdGravity pd(testing::seed002_subject_profile(), PdGravitySettings{});
  JointSample s;
  const JointVector ref{};
  const long before = testing::allocations();
  for (int k = 0; k < 2000; ++k) {
    for (std::size_t j = 0; j < kJointCount; ++j) {
      s.angle[j] = 0.1 * std::sin(0.01 * k + static_cast<double>(j));
      s.velocity[j] = k % 211 == 0 ? std::nan("") : 0.2 * std::cos(0.013 * k);
    }
    ASSERT_NE(pd.compute(ref, s).allocation, nullptr);
  }
  EXPECT_EQ(testing::allocations() - before, 0);
}

TEST(JointFeedbackAllocation, AnklePdStepIsAllocationFree) {
  AnklePdSettings settings;
  settings.butterworth = true;
  AnklePd pd(settings);
  double sum = 0.0;
  const long before = testing::allocations();
  for (int k = 0; k < 2000; ++k) sum += pd.step(0.0, 0.01 * std::sin(0.02 * k), 0.0);
  EXPECT_EQ(testing::allocations() - before, 0);
  EXPECT_TRUE(std::isfinite(sum));
}

}  // namespace
}  // namespace stance::control
