// Speed of the simulated subjects (design.md: measured here, never asserted in timed tests):
// one physics step of a standing subject, and 60 s of simulated standing advanced in 10 ms
// control ticks (6000 ticks, 60000 physics steps at 1 kHz). Argument 0: rung 1 (two-plane),
// 1: rung 2 (the 3-D MuJoCo model).
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "config/load.hpp"
#include "config/perturbation_set.hpp"
#include "sim/make_subject.hpp"
#include "sim/mujoco/perturbation_runner.hpp"

namespace {

using namespace stance;

config::Profile s1() {
  return config::load_profile_by_name(std::string(STANCE_SOURCE_DIR) + "/config/subjects/S1.toml");
}

std::vector<safety::ChannelCommand> baseline(const config::Profile& p) {
  std::vector<safety::ChannelCommand> out;
  for (const config::Muscle& m : p.muscles) out.push_back({m.channel, m.p_norm_us, m.amplitude_ma});
  return out;
}

void stand_up(sim::Subject& w, const std::vector<safety::ChannelCommand>& stim) {
  w.apply_stimulation(stim);
  w.begin_rise(0, from_seconds(3.0));
  w.advance_to(from_seconds(5.0));
}

sim::SimOptions options_for(const benchmark::State& state) {
  sim::SimOptions o;
  o.model = state.range(0) == 0 ? sim::SubjectModel::two_plane : sim::SubjectModel::three_d;
  return o;
}

void BM_PhysicsStep(benchmark::State& state) {
  const config::Profile p = s1();
  const auto subject = sim::make_subject(p, options_for(state));
  sim::Subject& w = *subject;
  stand_up(w, baseline(p));
  const Nanos dt = w.physics_step();
  for (auto _ : state) {
    w.advance_to(w.now() + dt);
    benchmark::DoNotOptimize(w.truth().com_m);
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["steps_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()),
                                                     benchmark::Counter::kIsRate);
}
BENCHMARK(BM_PhysicsStep)->ArgName("model")->Arg(0)->Arg(1);

void BM_SixtySecondsOfStanding(benchmark::State& state) {
  const config::Profile p = s1();
  const auto stim = baseline(p);
  for (auto _ : state) {
    state.PauseTiming();
    const auto subject = sim::make_subject(p, options_for(state));
    sim::Subject& w = *subject;
    stand_up(w, stim);
    state.ResumeTiming();
    const Nanos end = w.now() + from_seconds(60.0);
    while (w.now() < end) {
      w.advance_to(w.now() + from_ms(10));
      w.apply_stimulation(stim);
      benchmark::DoNotOptimize(w.plates());
      benchmark::DoNotOptimize(w.walker());
      benchmark::DoNotOptimize(w.joints());
    }
  }
  state.counters["realtime_factor"] = benchmark::Counter(
      60.0 * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_SixtySecondsOfStanding)->ArgName("model")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// Issue 13 "Speed": the reconstructed seed 000 set (config/perturbations/seed000.toml, 981
// perturbations, each with its 0.5 s recovery) on rung 2, every one from the same settled
// snapshot of S1 standing on its erect baseline; argument: threads.
void BM_Seed000PerturbationSet(benchmark::State& state) {
  const config::Profile p = s1();
  const auto stim = baseline(p);
  sim::MujocoSubject settled(p, sim::SimOptions{});
  stand_up(settled, stim);
  const config::PerturbationSet set = config::load_perturbation_set_by_name(
      std::string(STANCE_SOURCE_DIR) + "/config/perturbations/seed000.toml");
  sim::PerturbationRunOptions o;
  o.threads = static_cast<unsigned>(state.range(0));
  std::size_t fell = 0;
  for (auto _ : state) {
    const auto outcomes = sim::run_perturbations(settled, set.perturbations, set.recovery_s, stim, o);
    fell = 0;
    for (const auto& x : outcomes) fell += x.fell ? 1 : 0;
  }
  state.counters["perturbations"] = static_cast<double>(set.perturbations.size());
  state.counters["fell"] = static_cast<double>(fell);
}
BENCHMARK(BM_Seed000PerturbationSet)->ArgName("threads")->Arg(1)->Arg(2)->Iterations(1)
    ->Unit(benchmark::kSecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
