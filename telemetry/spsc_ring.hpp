#pragma once
// A bounded single-producer single-consumer ring: the control loop pushes, the publisher
// thread pops. Neither side ever waits on the other: a push into a full ring fails at once
// (the caller counts the drop) and a pop from an empty one returns false.
//
// Slots are constructed once from a prototype and then copy-assigned, so a T whose members
// keep their capacity on assignment (std::vector of the same size, std::string no longer than
// before) is pushed without allocating once the ring has cycled.
#include <atomic>
#include <cstddef>
#include <new>
#include <stdexcept>
#include <vector>

namespace stance::telemetry {

template <class T>
class SpscRing {
 public:
  SpscRing(std::size_t capacity, const T& prototype) : slots_(capacity, prototype) {
    if (capacity < 1) throw std::invalid_argument("SpscRing capacity must be >= 1");
  }
  SpscRing(const SpscRing&) = delete;
  SpscRing& operator=(const SpscRing&) = delete;

  // Producer only. False (and nothing changed) when the ring is full.
  bool try_push(const T& value) {
    const std::size_t tail = tail_.load(std::memory_order_relaxed);
    if (tail - head_.load(std::memory_order_acquire) == slots_.size()) return false;
    slots_[tail % slots_.size()] = value;
    tail_.store(tail + 1, std::memory_order_release);
    return true;
  }

  // Consumer only. False when the ring is empty; else `out` is assigned the oldest value.
  bool try_pop(T& out) {
    const std::size_t head = head_.load(std::memory_order_relaxed);
    if (head == tail_.load(std::memory_order_acquire)) return false;
    out = slots_[head % slots_.size()];
    head_.store(head + 1, std::memory_order_release);
    return true;
  }

  bool empty() const {
    return head_.load(std::memory_order_acquire) == tail_.load(std::memory_order_acquire);
  }
  std::size_t capacity() const { return slots_.size(); }

 private:
  std::vector<T> slots_;
  // On separate cache lines: the producer writes tail_, the consumer head_.
  alignas(64) std::atomic<std::size_t> head_{0};
  alignas(64) std::atomic<std::size_t> tail_{0};
};

}  // namespace stance::telemetry
