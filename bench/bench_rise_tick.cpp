// The longest control tick of a sit-to-stand (design.md: speed is measured here, never asserted
// in timed tests). S1 rises over 3 s on either rung, advanced in 10 ms ticks as app/sim_session.cpp
// advances it under the stimulator lock, with the erect baseline re-sent every tick; the
// counters report the wall time of the longest single advance_to of the rise and the first
// second of standing (max_tick_ms) and their mean (mean_tick_ms). A paced run has 10 ms per
// tick for all of it: a tick longer than that is a missed deadline, and the watchdog cannot
// write the stimulator meanwhile. Argument 0: rung 1 (two-plane), 1: rung 2 (3-D MuJoCo).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <string>
#include <vector>

#include "config/load.hpp"
#include "sim/make_subject.hpp"

namespace {

using namespace stance;

void BM_RiseTicks(benchmark::State& state) {
  const config::Profile p = config::load_profile_by_name(std::string(STANCE_SOURCE_DIR) +
                                                         "/config/subjects/S1.toml");
  std::vector<safety::ChannelCommand> stim;
  for (const config::Muscle& m : p.muscles) {
    stim.push_back({m.channel, m.p_norm_us, m.amplitude_ma});
  }
  sim::SimOptions o;
  o.model = state.range(0) == 0 ? sim::SubjectModel::two_plane : sim::SubjectModel::three_d;
  double max_s = 0.0, total_s = 0.0;
  long ticks = 0;
  for (auto _ : state) {
    state.PauseTiming();
    const auto subject = sim::make_subject(p, o);
    state.ResumeTiming();
    sim::Subject& w = *subject;
    w.apply_stimulation(stim);
    w.begin_rise(0, from_seconds(3.0));
    for (Nanos t = from_ms(10); t <= from_seconds(4.0); t += from_ms(10)) {
      const auto start = std::chrono::steady_clock::now();
      w.advance_to(t);
      const double took =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      max_s = std::max(max_s, took);
      total_s += took;
      ++ticks;
      w.apply_stimulation(stim);
    }
    benchmark::DoNotOptimize(w.truth().com_m);
  }
  state.counters["max_tick_ms"] = max_s * 1e3;
  state.counters["mean_tick_ms"] = ticks > 0 ? total_s / static_cast<double>(ticks) * 1e3 : 0.0;
}
BENCHMARK(BM_RiseTicks)
    ->ArgName("model")
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
