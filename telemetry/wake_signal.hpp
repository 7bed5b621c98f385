#pragma once
// Wakes the publisher thread when the control loop has pushed something, without the loop
// ever taking a lock or waiting: notify() is an atomic increment, plus a futex wake only while
// the consumer is actually asleep. The consumer sleeps with a timeout, so periodic work (JPEG
// frames, shutdown) needs no extra signal. An eventcount on a Linux futex.
#include <linux/futex.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdint>
#include <ctime>

namespace stance::telemetry {

class WakeSignal {
 public:
  // Producer: after pushing. Never blocks.
  void notify() {
    word_.fetch_add(1, std::memory_order_seq_cst);
    if (sleeping_.load(std::memory_order_seq_cst)) {
      syscall(SYS_futex, reinterpret_cast<std::uint32_t*>(&word_), FUTEX_WAKE_PRIVATE, 1, nullptr,
              nullptr, 0);
    }
  }

  // Consumer: `has_work` is checked after announcing the sleep, so a push that raced with it
  // either shows up there or changes the word and makes the futex wait return at once.
  template <class HasWork>
  void wait_for(std::chrono::nanoseconds timeout, HasWork has_work) {
    const std::uint32_t seen = word_.load(std::memory_order_seq_cst);
    sleeping_.store(true, std::memory_order_seq_cst);
    if (!has_work()) {
      timespec ts{};
      ts.tv_sec = static_cast<std::time_t>(timeout.count() / 1'000'000'000);
      ts.tv_nsec = static_cast<long>(timeout.count() % 1'000'000'000);
      syscall(SYS_futex, reinterpret_cast<std::uint32_t*>(&word_), FUTEX_WAIT_PRIVATE, seen, &ts,
              nullptr, 0);
    }
    sleeping_.store(false, std::memory_order_seq_cst);
  }

 private:
  static_assert(sizeof(std::atomic<std::uint32_t>) == sizeof(std::uint32_t) &&
                std::atomic<std::uint32_t>::is_always_lock_free);
  std::atomic<std::uint32_t> word_{0};
  std::atomic<bool> sleeping_{false};
};

}  // namespace stance::telemetry
