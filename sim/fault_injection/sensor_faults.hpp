#pragma once
// The two halves of a sensor fault, shared by every faulty sensor driver:
//   SampleGate  decides whether a sample reaches the reader at all, and which one
//               (off, drop, delay): it works on whole samples and their stamps;
//   ValueFaults changes the values of a delivered sample (stuck, noise, drift, offset, nan,
//               out_of_range): it works on the sample's numbers laid out as a flat array.
// Randomness (noise, drop, a nan or out_of_range rate below 1) comes from a per-fault seed, so
// a scenario replays bit for bit.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <optional>
#include <span>
#include <vector>

#include "core/time.hpp"
#include "sim/fault_injection/fault_spec.hpp"
#include "sim/noise.hpp"

namespace stance::sim::faults {

// A fault as the injector hands it to a driver: the spec and its own random stream.
struct ScheduledFault {
  FaultSpec spec;
  std::uint64_t seed = 0;
};

class ValueFaults {
 public:
  struct Entry {
    ScheduledFault fault;
    std::vector<std::size_t> components;  // indices into the flat array it changes
    double out_of_range_value = 0.0;
  };
  explicit ValueFaults(std::vector<Entry> entries);

  bool empty() const { return states_.empty(); }
  // Changes `values` in place for every fault active at `now`, in the order given.
  void apply(Nanos now, std::span<double> values);

 private:
  struct State {
    Entry entry;
    Rng rng;
    bool frozen = false;
    std::vector<double> held;  // stuck: the values at the onset
  };
  std::vector<State> states_;
};

// Sample is one of core/sensors.hpp's samples with a `stamp` (PlateSample, WalkerSample,
// JointSample). Only off, delay and drop faults are given to a gate.
template <class Sample>
class SampleGate {
 public:
  explicit SampleGate(std::vector<ScheduledFault> faults) {
    for (ScheduledFault& f : faults) {
      if (f.spec.mode == Mode::delay) {
        max_delay_ = std::max(max_delay_, from_seconds(*f.spec.magnitude));
      }
      const std::uint64_t seed = f.seed;
      states_.push_back({std::move(f), Rng(seed)});
    }
  }

  bool empty() const { return states_.empty(); }

  // What the reader gets at `now` when the sensor's newest sample is `fresh`; nullopt when
  // nothing arrives (the reader keeps its old sample, whose stamp then ages).
  std::optional<Sample> pass(Nanos now, const Sample& fresh) {
    if (max_delay_ > 0) remember(fresh, now);
    Nanos delay = 0;
    for (const State& s : states_) {
      if (s.fault.spec.mode == Mode::delay && s.fault.spec.active_at(now)) {
        delay = std::max(delay, from_seconds(*s.fault.spec.magnitude));
      }
    }
    std::optional<Sample> out = fresh;
    if (delay > 0) out = newest_at_or_before(now - delay);
    for (State& s : states_) {
      if (!s.fault.spec.active_at(now)) continue;
      if (s.fault.spec.mode == Mode::off) return std::nullopt;
      if (s.fault.spec.mode == Mode::drop) {
        // One draw per sensor sample, so reading one sample twice gives one answer.
        if (!s.decided || s.decided_stamp != fresh.stamp) {
          s.decided = true;
          s.decided_stamp = fresh.stamp;
          s.dropped = s.rng.uniform01() < *s.fault.spec.rate;
        }
        if (s.dropped) return std::nullopt;
      }
    }
    return out;
  }

 private:
  struct State {
    ScheduledFault fault;
    Rng rng;
    bool decided = false;
    Nanos decided_stamp = 0;
    bool dropped = false;
  };

  void remember(const Sample& fresh, Nanos now) {
    if (history_.empty() || fresh.stamp > history_.back().stamp) history_.push_back(fresh);
    // Keep the newest sample at least max_delay_ old and everything after it.
    while (history_.size() >= 2 && history_[1].stamp <= now - max_delay_) history_.pop_front();
  }

  std::optional<Sample> newest_at_or_before(Nanos t) const {
    for (auto it = history_.rbegin(); it != history_.rend(); ++it) {
      if (it->stamp <= t) return *it;
    }
    return std::nullopt;  // the delay is longer than the sensor has been running
  }

  std::vector<State> states_;
  Nanos max_delay_ = 0;
  std::deque<Sample> history_;
};

// The gate's and the value faults' shares of one device's faults.
std::vector<ScheduledFault> sample_faults_of(const std::vector<ScheduledFault>& faults);
std::vector<ScheduledFault> value_faults_of(const std::vector<ScheduledFault>& faults);

}  // namespace stance::sim::faults
