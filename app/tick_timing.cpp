#include "app/tick_timing.hpp"

#include <algorithm>
#include <cmath>

namespace stance::app {

namespace {
constexpr Nanos kUs = 1'000;
// Bucket ranges: [start, end) in ns with a step; the last range ends at 10 s.
struct Range {
  Nanos start, end, step;
};
constexpr std::array<Range, 4> kRanges{{{0, 1'000 * kUs, kUs},
                                         {1'000 * kUs, 10'000 * kUs, 10 * kUs},
                                         {10'000 * kUs, 100'000 * kUs, 100 * kUs},
                                         {100'000 * kUs, 10'000'000 * kUs, 1'000 * kUs}}};
}  // namespace

std::size_t LatencyHistogram::bucket_of(Nanos v) {
  std::size_t first = 0;
  for (const Range& r : kRanges) {
    if (v < r.end) return first + static_cast<std::size_t>((v - r.start) / r.step);
    first += static_cast<std::size_t>((r.end - r.start) / r.step);
  }
  return kBuckets - 1;  // above 10 s
}

Nanos LatencyHistogram::upper_edge(std::size_t bucket) {
  std::size_t first = 0;
  for (const Range& r : kRanges) {
    const auto n = static_cast<std::size_t>((r.end - r.start) / r.step);
    if (bucket < first + n) return r.start + static_cast<Nanos>(bucket - first + 1) * r.step;
    first += n;
  }
  return kRanges.back().end;
}

void LatencyHistogram::add(Nanos value) {
  const Nanos v = std::max<Nanos>(value, 0);
  ++counts_[bucket_of(v)];
  ++count_;
  max_ = std::max(max_, v);
}

Nanos LatencyHistogram::percentile(double p) const {
  if (count_ == 0) return 0;
  const double clamped = std::clamp(p, 0.0, 1.0);
  const auto wanted = std::max<std::uint64_t>(
      1, static_cast<std::uint64_t>(std::ceil(clamped * static_cast<double>(count_))));
  std::uint64_t seen = 0;
  for (std::size_t b = 0; b < kBuckets; ++b) {
    seen += counts_[b];
    if (seen >= wanted) return b == kBuckets - 1 ? max_ : std::min(upper_edge(b), max_);
  }
  return max_;
}

void TickTiming::add(Nanos late, Nanos took) {
  lateness.add(late);
  duration.add(took);
  if (late > period) ++late_by_a_period;
  if (took > period) ++overran;
}

}  // namespace stance::app
