// The replay: a noise-free recording of the simulated subject, replayed open loop with the
// profile it was recorded with, gives back the recorded walker forces and CoP.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>

#include "design/identify/replay.hpp"
#include "tests/design_identify/identify_helpers.hpp"

namespace stance::design::identify {
namespace {

using testing::s1;

sim::SimOptions noise_free(std::uint64_t seed) {
  sim::SimOptions o;
  o.seed = seed;
  o.sensor_noise_scale = 0.0;
  o.postural_noise_scale = 0.0;
  return o;
}

TEST(IdentifyReplay, ReproducesANoiseFreeRecordingOpenLoop) {
  const auto ticks = testing::record_session(s1(), noise_free(3));
  const RecordedSession session = analyse(testing::columns_of(ticks, s1()), s1());
  ASSERT_EQ(session.pulls.size(), 4u);
  EXPECT_EQ(session.end_row, ticks.size());
  Replay replay(session, ReplayOptions{});
  const auto start = std::chrono::steady_clock::now();
  const SimulatedSignals& sim = replay.simulate(s1());
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  RecordProperty("replay_seconds", std::to_string(seconds));
  std::printf("one replay of %.1f s: %.3f s wall\n", to_seconds(session.t.back()), seconds);
  ASSERT_FALSE(sim.fell);
  double worst_walker = 0.0, worst_cop = 0.0;
  for (std::size_t k = 0; k < session.fit_rows.size(); ++k) {
    const std::size_t i = session.fit_rows[k];
    worst_walker = std::max({worst_walker, std::abs(sim.walker_x_n[k] - session.columns.walker_x_n[i]),
                             std::abs(sim.walker_y_n[k] - session.columns.walker_y_n[i])});
    worst_cop = std::max({worst_cop, std::abs(sim.cop_x_mm[k] - session.columns.cop_x_mm[i]),
                          std::abs(sim.cop_y_mm[k] - session.columns.cop_y_mm[i])});
  }
  EXPECT_LT(worst_walker, 1e-6);
  EXPECT_LT(worst_cop, 1e-6);
}

TEST(IdentifyReplay, PullsAreReconstructedAtTheTickThatFiredThem) {
  const auto ticks = testing::record_session(s1(), noise_free(3));
  const RecordedSession session = analyse(testing::columns_of(ticks, s1()), s1());
  ASSERT_EQ(session.pulls.size(), 4u);
  const double bw = s1().subject.weight_n();
  const PullDirection dirs[] = {PullDirection::fo, PullDirection::ri, PullDirection::ba, PullDirection::le};
  const double pct[] = {s1().pulls.fo_pct_bw, s1().pulls.ri_pct_bw, s1().pulls.ba_pct_bw, s1().pulls.le_pct_bw};
  const double at_s[] = {7.0, 12.0, 17.0, 22.0};
  for (std::size_t p = 0; p < 4; ++p) {
    EXPECT_EQ(session.pulls[p].profile.direction, dirs[p]);
    EXPECT_NEAR(session.pulls[p].profile.peak_n, pct[p] * 0.01 * bw, 1e-9);
    EXPECT_NEAR(to_seconds(session.t[session.pulls[p].onset_row]), at_s[p], 0.0101);
  }
}

}  // namespace
}  // namespace stance::design::identify
