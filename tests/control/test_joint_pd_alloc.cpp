// PdGravity::compute and AnklePd::step must not allocate after construction (they run on the
// control thread every tick). This binary replaces the global operator new to count allocations.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>

#include "control/ankle_pd.hpp"
#include "control/pd_gravity.hpp"
#include "joint_test_profiles.hpp"

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

// GCC cannot see that these replace each other and warns that free() does not match new.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void* operator new(std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
#pragma GCC diagnostic pop

namespace stance::control {
namespace {

TEST(JointFeedbackAllocation, PdGravityComputeIsAllocationFree) {
  PdGravity pd(testing::seed002_subject_profile(), PdGravitySettings{});
  JointSample s;
  const JointVector ref{};
  const long before = g_allocations.load();
  for (int k = 0; k < 2000; ++k) {
    for (std::size_t j = 0; j < kJointCount; ++j) {
      s.angle[j] = 0.1 * std::sin(0.01 * k + static_cast<double>(j));
      s.velocity[j] = k % 211 == 0 ? std::nan("") : 0.2 * std::cos(0.013 * k);
    }
    ASSERT_NE(pd.compute(ref, s).allocation, nullptr);
  }
  EXPECT_EQ(g_allocations.load() - before, 0);
}

TEST(JointFeedbackAllocation, AnklePdStepIsAllocationFree) {
  AnklePdSettings settings;
  settings.butterworth = true;
  AnklePd pd(settings);
  double sum = 0.0;
  const long before = g_allocations.load();
  for (int k = 0; k < 2000; ++k) sum += pd.step(0.0, 0.01 * std::sin(0.02 * k), 0.0);
  EXPECT_EQ(g_allocations.load() - before, 0);
  EXPECT_TRUE(std::isfinite(sum));
}

}  // namespace
}  // namespace stance::control
