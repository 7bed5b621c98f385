// The jitter statistics of paced runs (app/tick_timing.hpp): percentiles exact to a bucket's
// step, in fixed memory.
#include <gtest/gtest.h>

#include "app/tick_timing.hpp"

namespace stance::app {
namespace {

TEST(LatencyHistogram, PercentilesAreExactToTheStep) {
  LatencyHistogram h;
  EXPECT_EQ(h.percentile(0.5), 0) << "empty";
  for (int us = 1; us <= 1000; ++us) h.add(from_us(us) - 1);  // 0.999 us ... 999.999 us
  EXPECT_EQ(h.count(), 1000u);
  EXPECT_EQ(h.percentile(0.5), from_us(500));   // 1 us steps below 1 ms
  EXPECT_EQ(h.percentile(0.99), from_us(990));
  EXPECT_EQ(h.percentile(1.0), from_us(1000) - 1) << "capped at the largest value";
  EXPECT_EQ(h.max(), from_us(1000) - 1);
}

TEST(LatencyHistogram, CoarserStepsForLongerValuesAndNegativesCountAsZero) {
  LatencyHistogram h;
  h.add(-from_us(5));       // early: 0
  h.add(from_us(2345));     // 10 us steps: bucket edge 2350 us
  h.add(from_ms(42) + 7);   // 100 us steps: 42.1 ms
  h.add(from_ms(1234));     // 1 ms steps: 1235 ms
  h.add(from_seconds(20));  // above 10 s: its own bucket, capped at the max
  EXPECT_EQ(h.percentile(0.2), from_us(1));
  EXPECT_EQ(h.percentile(0.4), from_us(2350));
  EXPECT_EQ(h.percentile(0.6), from_us(42100));
  EXPECT_EQ(h.percentile(0.8), from_ms(1235));
  EXPECT_EQ(h.percentile(1.0), from_seconds(20));
}

TEST(TickTiming, CountsTicksLateByAPeriodAndWorkOverAPeriod) {
  TickTiming t;
  t.period = from_ms(10);
  t.add(from_us(50), from_us(20));
  t.add(from_ms(10), from_ms(10));      // exactly a period: not over
  t.add(from_ms(10) + 1, from_ms(12));  // both over
  EXPECT_EQ(t.lateness.count(), 3u);
  EXPECT_EQ(t.late_by_a_period, 1u);
  EXPECT_EQ(t.overran, 1u);
  EXPECT_EQ(t.duration.max(), from_ms(12));
}

}  // namespace
}  // namespace stance::app
