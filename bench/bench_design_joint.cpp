// stance-design joint, step 3 (seed 000 000_cc065218b069bf0a.txt §II.D): Levenberg-Marquardt
// epochs of the 9-22-16 network (588 weights) on seed 000's 4672 postures (3270 training
// samples, 52320 residuals). The data are synthetic, a smooth 9 -> 16 map into [0, 1]: an
// epoch's cost depends on the sizes, not on the values. Each run includes the setup (split,
// normalisation, Ceres problem) and epoch 0's evaluation; the cost of one epoch is the
// difference between the epochs:3 and epochs:1 runs, divided by 2.
//   cmake --build build --target bench_design_joint && ./build/bench/bench_design_joint
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>

#include "design/joint/data_split.hpp"
#include "design/joint/network_training.hpp"

namespace {

using namespace stance::design::joint;

TrainingData seed000_sized_data() {
  constexpr Eigen::Index kInputs = 9, kOutputs = 16, kPostures = 4672;
  std::mt19937_64 rng(4672);
  Eigen::MatrixXd mix(kOutputs, kInputs);
  for (Eigen::Index k = 0; k < mix.size(); ++k) mix(k) = 3.0 * uniform_symmetric(rng);
  TrainingData d{Eigen::MatrixXd(kInputs, kPostures), Eigen::MatrixXd(kOutputs, kPostures)};
  for (Eigen::Index s = 0; s < kPostures; ++s) {
    for (Eigen::Index i = 0; i < kInputs; ++i) d.inputs(i, s) = 0.2 * uniform_symmetric(rng);  // rad
    const Eigen::VectorXd a = mix * d.inputs.col(s);
    for (Eigen::Index k = 0; k < kOutputs; ++k) {
      d.targets(k, s) = 0.4 + 0.3 * std::tanh(a[k]) + 0.1 * std::sin(3.0 * d.inputs(k % kInputs, s));
    }
  }
  return d;
}

void BM_Seed000Training(benchmark::State& state) {
  const TrainingData data = seed000_sized_data();
  TrainingOptions options;  // 9-22-16, seed 0
  options.max_epochs = static_cast<std::size_t>(state.range(0));
  for (auto _ : state) {
    TrainingResult r = train_network(data, options);
    benchmark::DoNotOptimize(r.history.back().training_mse);
  }
  state.counters["epochs"] = static_cast<double>(options.max_epochs);
}
BENCHMARK(BM_Seed000Training)->ArgName("epochs")->Arg(1)->Arg(3)->Unit(benchmark::kMillisecond)->Iterations(2);

}  // namespace

BENCHMARK_MAIN();
