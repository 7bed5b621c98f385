#include "sim/fault_injection/sensor_faults.hpp"

#include <cmath>
#include <limits>

namespace stance::sim::faults {

ValueFaults::ValueFaults(std::vector<Entry> entries) {
  for (Entry& e : entries) {
    const std::uint64_t seed = e.fault.seed;
    states_.push_back({std::move(e), Rng(seed), false, {}});
  }
}

void ValueFaults::apply(Nanos now, std::span<double> values) {
  for (State& s : states_) {
    const FaultSpec& spec = s.entry.fault.spec;
    if (!spec.active_at(now)) {
      s.frozen = false;
      continue;
    }
    const std::vector<std::size_t>& comps = s.entry.components;
    // A rate below 1 hits a fraction of the samples, all selected components together.
    const auto hits = [&] { return !spec.rate || s.rng.uniform01() < *spec.rate; };
    switch (spec.mode) {
      case Mode::stuck:
        if (!s.frozen) {
          s.held.clear();
          for (std::size_t c : comps) s.held.push_back(values[c]);
          s.frozen = true;
        }
        for (std::size_t k = 0; k < comps.size(); ++k) values[comps[k]] = s.held[k];
        break;
      case Mode::noise:
        for (std::size_t c : comps) values[c] += *spec.magnitude * s.rng.normal();
        break;
      case Mode::drift: {
        const double grown = *spec.magnitude * to_seconds(now - spec.onset);
        for (std::size_t c : comps) values[c] += grown;
        break;
      }
      case Mode::offset:
        for (std::size_t c : comps) values[c] += *spec.magnitude;
        break;
      case Mode::nan:
        if (hits()) {
          for (std::size_t c : comps) values[c] = std::numeric_limits<double>::quiet_NaN();
        }
        break;
      case Mode::out_of_range:
        if (hits()) {
          for (std::size_t c : comps) values[c] = s.entry.out_of_range_value;
        }
        break;
      default:
        break;  // sample modes are the gate's
    }
  }
}

namespace {
bool gate_mode(Mode m) { return m == Mode::off || m == Mode::delay || m == Mode::drop; }
}  // namespace

std::vector<ScheduledFault> sample_faults_of(const std::vector<ScheduledFault>& faults) {
  std::vector<ScheduledFault> out;
  for (const ScheduledFault& f : faults) {
    if (gate_mode(f.spec.mode)) out.push_back(f);
  }
  return out;
}

std::vector<ScheduledFault> value_faults_of(const std::vector<ScheduledFault>& faults) {
  std::vector<ScheduledFault> out;
  for (const ScheduledFault& f : faults) {
    if (!gate_mode(f.spec.mode)) out.push_back(f);
  }
  return out;
}

}  // namespace stance::sim::faults
