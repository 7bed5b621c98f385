// CopController::compute must not allocate after construction (it runs on the control
// thread every tick). allocation_counter.cpp counts them.
#include <gtest/gtest.h>

#include <cmath>

#include "allocation_counter.hpp"
#include "control/cop_controller.hpp"
#include "test_profiles.hpp"

namespace stance::control {
namespace {

void run_ticks_without_allocating(config::Profile profile) {
  CopController ctl(profile);
  Setpoint sp = testing::closed_loop_setpoint(profile, {10.0, -5.0});
  CopMeasurement valid;
  valid.valid = true;
  CopMeasurement invalid;
  invalid.valid = false;
  invalid.why_invalid = "left plate fz is not finite (long enough to need the heap)";

  const long before = testing::allocations();
  for (int k = 0; k < 2000; ++k) {
    sp.closed_loop = (k / 300) % 3 != 0;        // open, closed, closed, open, ...
    sp.reset_integrators = k % 300 == 0;
    valid.cop_m = {0.03 * std::sin(0.01 * k), 0.02 * std::cos(0.013 * k)};
    const StimRequest& out = ctl.compute(sp, k % 97 == 0 ? invalid : valid);
    ASSERT_EQ(out.pw_us.size(), profile.muscles.size());
  }
  EXPECT_EQ(testing::allocations() - before, 0);
}

TEST(CopControllerAllocation, ComputeIsAllocationFreeUnfiltered) {
  run_ticks_without_allocating(testing::s1_s2_like_profile());
}

TEST(CopControllerAllocation, ComputeIsAllocationFreeFiltered) {
  auto profile = testing::s1_s2_like_profile();
  profile.control.cop_filter = config::CopFilter::butterworth3_10hz;
  run_ticks_without_allocating(profile);
}

TEST(CopControllerAllocation, TheCounterSeesAllocations) {
  const long before = testing::allocations();
  static std::vector<double>* volatile sink = nullptr;  // volatile: not optimised away
  sink = new std::vector<double>(100);
  delete sink;
  EXPECT_GE(testing::allocations() - before, 2) << "the counting operator new is not in use";
}

}  // namespace
}  // namespace stance::control
