// The queue between the control loop and the telemetry publisher thread (telemetry/
// spsc_ring.hpp, wake_signal.hpp), with real threads: also run under ThreadSanitizer
// (ctest label threads, scripts/test).
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cstdint>
#include <thread>
#include <vector>

#include "telemetry/spsc_ring.hpp"
#include "telemetry/wake_signal.hpp"

namespace {

using namespace stance::telemetry;

TEST(SpscRing, FullRingRefusesAndKeepsOrder) {
  SpscRing<int> r(3, 0);
  EXPECT_TRUE(r.try_push(1));
  EXPECT_TRUE(r.try_push(2));
  EXPECT_TRUE(r.try_push(3));
  EXPECT_FALSE(r.try_push(4));  // full: refused at once
  int v = 0;
  ASSERT_TRUE(r.try_pop(v));
  EXPECT_EQ(v, 1);
  EXPECT_TRUE(r.try_push(4));
  for (int expected : {2, 3, 4}) {
    ASSERT_TRUE(r.try_pop(v));
    EXPECT_EQ(v, expected);
  }
  EXPECT_FALSE(r.try_pop(v));
  EXPECT_TRUE(r.empty());
}

TEST(SpscRing, ConcurrentProducerAndConsumerLoseAndReorderNothing) {
  // The producer retries refused pushes, so every value must come out, once, in order.
  SpscRing<std::uint64_t> r(16, 0);
  constexpr std::uint64_t kCount = 200000;
  std::uint64_t refused = 0;
  std::thread producer([&] {
    for (std::uint64_t i = 1; i <= kCount; ++i) {
      while (!r.try_push(i)) ++refused;
    }
  });
  std::uint64_t expected = 1;
  std::uint64_t out_of_order = 0;
  std::uint64_t v = 0;
  while (expected <= kCount) {
    if (!r.try_pop(v)) continue;
    if (v != expected) ++out_of_order;
    expected = v + 1;
  }
  producer.join();
  EXPECT_EQ(out_of_order, 0u);
  EXPECT_EQ(expected, kCount + 1);
  EXPECT_TRUE(r.empty());
}

TEST(SpscRing, AssignsIntoPreallocatedSlots) {
  // A vector slot of the right size keeps its buffer across pushes: no allocation per push.
  SpscRing<std::vector<int>> r(2, std::vector<int>(8, 0));
  std::vector<int> v(8, 7);
  std::vector<int> out(8, 0);
  ASSERT_TRUE(r.try_push(v));
  ASSERT_TRUE(r.try_pop(out));
  const int* buffer_before = out.data();
  v.assign(8, 9);
  ASSERT_TRUE(r.try_push(v));
  ASSERT_TRUE(r.try_pop(out));
  EXPECT_EQ(out.data(), buffer_before);
  EXPECT_EQ(out[3], 9);
}

// The publisher's loop: sleep on the signal until the ring has work, pop everything. Every value
// pushed arrives, although the producer never waits and the consumer sleeps between bursts.
TEST(WakeSignal, AConsumerSleepingOnTheSignalSeesEveryPush) {
  SpscRing<std::uint64_t> r(64, 0);
  WakeSignal wake;
  constexpr std::uint64_t kCount = 20000;
  std::atomic<bool> done{false};
  std::uint64_t received = 0, last = 0;
  bool ordered = true;
  std::thread consumer([&] {
    std::uint64_t v = 0;
    while (true) {
      const bool finished = done.load();
      while (r.try_pop(v)) {
        ordered = ordered && v == last + 1;
        last = v;
        ++received;
      }
      if (finished) break;
      wake.wait_for(std::chrono::milliseconds(5), [&] { return !r.empty() || done.load(); });
    }
  });
  for (std::uint64_t i = 1; i <= kCount; ++i) {
    while (!r.try_push(i)) std::this_thread::yield();
    wake.notify();
  }
  done.store(true);
  wake.notify();
  consumer.join();
  EXPECT_EQ(received, kCount);
  EXPECT_TRUE(ordered);
}

// notify() must wake a consumer asleep on the signal, not leave it to its timeout: the
// consumer sleeps with a 60 s timeout, so a notify that does not wake makes each round take a
// minute and fail the 20 s bound (far beyond any scheduling noise; a working round takes the
// producer's 20 ms pause plus the wake-up).
TEST(WakeSignal, NotifyWakesASleepingConsumerLongBeforeItsTimeout) {
  SpscRing<std::uint64_t> r(16, 0);
  WakeSignal wake;
  constexpr int kRounds = 10;
  int pushed_items = 0;
  std::atomic<int> woken{0};
  std::thread consumer([&] {
    std::uint64_t v = 0;
    for (int i = 0; i < kRounds; ++i) {
      while (!r.try_pop(v)) wake.wait_for(std::chrono::seconds(60), [&] { return !r.empty(); });
      woken.fetch_add(1);
    }
  });
  for (int i = 0; i < kRounds; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));  // the consumer is asleep by now
    const auto pushed = std::chrono::steady_clock::now();
    r.try_push(static_cast<std::uint64_t>(i));
    ++pushed_items;
    wake.notify();
    while (woken.load() <= i && std::chrono::steady_clock::now() - pushed < std::chrono::seconds(20)) {
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    if (woken.load() <= i) {
      ADD_FAILURE() << "round " << i << ": the consumer was not woken within 20 s";
      break;
    }
  }
  // After a failure, give the consumer its remaining items so that it ends (at its timeout).
  for (; pushed_items < kRounds; ++pushed_items) r.try_push(0);
  wake.notify();
  consumer.join();
}

}  // namespace
