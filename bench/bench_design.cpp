// Speed of `stance-design tune` (issue 12 §5; reported, never asserted): one evaluation of
// config/problems/cop_S1.toml's full evaluation set (the feedback half of seed 001's protocol:
// 4 postures x 3 trials x 12 pulls), and tune evaluations per second through the thread-pool
// bfe on a short set (S1 erect, two RI pulls) with 1 and 2 threads.
#include <benchmark/benchmark.h>

#include <filesystem>

#include <pagmo/problem.hpp>

#include "config/load.hpp"
#include "design/tune_bfe.hpp"
#include "design/tune_problem.hpp"

namespace {

using namespace stance;

std::shared_ptr<const design::CopTuningContext> context_for(const design::TuneProblem& problem) {
  auto c = std::make_shared<design::CopTuningContext>();
  c->profile = config::load_profile_by_name("S1");
  c->problem = problem;
  c->baseline = design::measure_baseline(c->profile, problem.set);
  return c;
}

design::TuneProblem cop_s1() {
  return design::load_tune_problem(std::filesystem::path(STANCE_SOURCE_DIR) / "config/problems/cop_S1.toml");
}

// The profile's own (Table 3) gains as the decision vector.
pagmo::vector_double table3(const design::CopTuningContext& c) {
  pagmo::vector_double x;
  for (const design::SearchedParameter& p : c.problem.parameters) {
    const config::PidGains& g = p.name.rfind("ap.", 0) == 0 ? c.profile.gains_ap : c.profile.gains_ml;
    const std::string k = p.name.substr(3);
    x.push_back(k == "kp" ? g.kp : k == "kd" ? g.kd : k == "ki" ? g.ki : g.n);
  }
  return x;
}

void BM_OneEvaluationOfCopS1FullSet(benchmark::State& state) {
  static const auto context = context_for(cop_s1());
  const design::CopTuningProblem problem(context);
  const pagmo::vector_double x = table3(*context);
  for (auto _ : state) benchmark::DoNotOptimize(problem.fitness(x));
}
BENCHMARK(BM_OneEvaluationOfCopS1FullSet)->Unit(benchmark::kSecond)->Iterations(1);

void BM_TuneEvaluationsPerSecond(benchmark::State& state) {
  design::TuneProblem small = cop_s1();
  small.set.postures = {"erect"};
  small.set.directions = {PullDirection::ri};
  small.set.trials = 1;
  small.set.pulls_per_direction = 2;
  static const auto context = context_for(small);
  const pagmo::problem problem{design::CopTuningProblem(context)};
  const pagmo::bfe bfe{design::ThreadPoolBfe(static_cast<std::size_t>(state.range(0)))};
  const pagmo::vector_double x0 = table3(*context);
  pagmo::vector_double batch;
  for (int i = 0; i < 8; ++i) batch.insert(batch.end(), x0.begin(), x0.end());
  for (auto _ : state) benchmark::DoNotOptimize(bfe(problem, batch));
  state.counters["evaluations/s"] = benchmark::Counter(8.0 * static_cast<double>(state.iterations()),
                                                       benchmark::Counter::kIsRate);
}
BENCHMARK(BM_TuneEvaluationsPerSecond)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
