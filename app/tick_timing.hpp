#pragma once
// How late each paced control tick started and how long it ran: the jitter a real-time run
// is judged by (the kernel here is not PREEMPT_RT: measured, not promised). Values go into a
// log-linear histogram (1 us steps up to 1 ms, 10 us to 10 ms, 100 us to 100 ms, 1 ms to
// 10 s, one bucket above), so a session of any length keeps fixed memory and a percentile is
// exact to its step.
#include <array>
#include <cstdint>

#include "core/time.hpp"

namespace stance::app {

class LatencyHistogram {
 public:
  void add(Nanos value);  // a negative value (early) counts as 0
  std::uint64_t count() const { return count_; }
  Nanos max() const { return max_; }
  // The smallest bucket upper edge at or below which a fraction p (0-1] of the values lie,
  // capped at the largest value seen; 0 when empty.
  Nanos percentile(double p) const;

 private:
  static constexpr std::size_t kBuckets = 1000 + 900 + 900 + 9900 + 1;
  static std::size_t bucket_of(Nanos v);
  static Nanos upper_edge(std::size_t bucket);

  std::array<std::uint64_t, kBuckets> counts_{};
  std::uint64_t count_ = 0;
  Nanos max_ = 0;
};

struct TickTiming {
  Nanos period = 0;
  LatencyHistogram lateness;  // tick start - its scheduled time
  LatencyHistogram duration;  // tick start to the end of its work (sensors to commands sent)
  std::uint64_t late_by_a_period = 0;  // ticks that started more than a period late
  std::uint64_t overran = 0;           // ticks whose work took longer than a period

  void add(Nanos late, Nanos took);
};

}  // namespace stance::app
