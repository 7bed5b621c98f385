// Thousands of random sequences of commands, sensor values (NaN, huge, negative included) and
// faults through the pure tick. After every tick: every interlock invariant holds (an
// independent checker and direct assertions), no fault has cleared without an ack, the e-stop
// is stim_off at once, and a latching demand is a fault in the same tick.
#include <cstdlib>

#include "config/load.hpp"
#include "pure_rig.hpp"

namespace stance::safety::testing {
namespace {

int sequences(int fallback) {
  // STANCE_RANDOM_SEQUENCES raises the count for a soak run; the default keeps ctest quick.
  const char* env = std::getenv("STANCE_RANDOM_SEQUENCES");
  return env ? std::max(1, std::atoi(env)) : fallback;
}
constexpr int kTicks = 600;  // 6 s of 100 Hz control per sequence: past a 3 s stand ramp

TEST(Randomised, InvariantsHoldAndNoFaultClearsWithoutAck) {
  // Joint floors below p_norm on every other muscle, so the joint and blend floors differ from
  // the CoP mode's (issue 14's joint_min_us).
  config::Profile profile = config::load_profile_by_name("S1");
  for (std::size_t i = 0; i < profile.muscles.size(); i += 2) {
    profile.muscles[i].joint_min_us = profile.muscles[i].p_norm_us / 2;
  }
  Totals totals;
  const int n = sequences(2000);
  for (int seq = 0; seq < n; ++seq) {
    const std::uint64_t seed = 1000 + static_cast<std::uint64_t>(seq);
    PureRig rig(seed, profile);
    for (int tick = 0; tick < kTicks; ++tick) {
      if (rig.inputs().one_in(100)) rig.inputs().randomise(rig.sensors());  // ~every second
      check_tick(profile, rig.tick(), totals, seed, tick);
      if (::testing::Test::HasFatalFailure()) return;
    }
  }
  expect_coverage(totals, n, "pure tick");
}

}  // namespace
}  // namespace stance::safety::testing
