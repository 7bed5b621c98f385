// Batch evaluation throughput through the MPI batch fitness evaluator (issue 12 §5: "MPI with
// 1, 2 and 4 ranks on localhost (reported, not asserted)"). The problem's fitness costs a fixed
// amount of arithmetic (about 1 ms on this project's machines; BM_OneEvaluation says how much
// exactly), like a small stand-in for one evaluation of a tune's evaluation set.
//
// The program must itself be launched under mpirun to use more than one rank; rank 0 runs the
// benchmarks and the other ranks serve batches until it is done:
//   build/bench/bench_mpi                                  (no MPI: serial, the reference)
//   mpirun --allow-run-as-root --oversubscribe -np 1 build/bench/bench_mpi
//   mpirun --allow-run-as-root --oversubscribe -np 2 build/bench/bench_mpi
//   mpirun --allow-run-as-root --oversubscribe -np 4 build/bench/bench_mpi
// (--allow-run-as-root only as root; --oversubscribe when there are fewer cores than ranks;
// in containers also OMPI_MCA_btl_vader_single_copy_mechanism=none, which MpiSession sets
// when unset.) items_per_second is fitness evaluations per wall-clock second, in both
// benchmarks; BM_MpiBatch's over BM_OneEvaluation's is the speed-up, which cannot pass the
// number of free cores. BM_MpiBatch's CPU column is rank 0's own time: its share plus waiting.
#include <benchmark/benchmark.h>
#include <pagmo/bfe.hpp>
#include <pagmo/problem.hpp>
#include <pagmo/types.hpp>

#include <cstdio>
#include <string>
#include <utility>

#include "design/mpi/mpi_bfe.hpp"
#include "design/mpi/mpi_session.hpp"

namespace {

using stance::design::MpiBfe;
using stance::design::MpiSession;

// A fitness of fixed cost: a dependent chain of multiply-adds (no libm, no memory traffic),
// seeded by the decision vector so the compiler cannot hoist it out of the benchmark loop.
class FixedCostProblem {
 public:
  static constexpr int kSteps = 300000;

  [[nodiscard]] pagmo::vector_double fitness(const pagmo::vector_double& x) const {
    double a = 0.5 + 0.1 * x[0];
    double b = 0.25 + 0.1 * x[1];
    for (int i = 0; i < kSteps; ++i) {
      a = a * 0.999999 + b * 1e-6;
      b = b * 0.999998 + a * 2e-6;
    }
    return {a + b};
  }
  [[nodiscard]] std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const {
    return {{-1.0, -1.0}, {1.0, 1.0}};
  }
  [[nodiscard]] std::string get_name() const { return "fixed-cost arithmetic"; }
};

pagmo::vector_double batch_of(std::size_t count) {
  pagmo::vector_double dvs;
  for (std::size_t i = 0; i < count; ++i) {
    dvs.push_back(-1.0 + 2.0 * static_cast<double>(i) / static_cast<double>(count));
    dvs.push_back(0.5);
  }
  return dvs;
}

void BM_OneEvaluation(benchmark::State& state) {
  const pagmo::problem problem{FixedCostProblem{}};
  const pagmo::vector_double x{0.1, 0.2};
  for (auto _ : state) {
    benchmark::DoNotOptimize(problem.fitness(x));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_OneEvaluation)->Unit(benchmark::kMillisecond)->UseRealTime();

// One batch of range(0) decision vectors, as pso_gen or sga hand MpiBfe a population.
void BM_MpiBatch(benchmark::State& state) {
  const pagmo::problem problem{FixedCostProblem{}};
  const pagmo::bfe evaluator{MpiBfe{}};
  const auto count = static_cast<std::size_t>(state.range(0));
  const pagmo::vector_double dvs = batch_of(count);
  for (auto _ : state) {
    benchmark::DoNotOptimize(evaluator(problem, dvs));
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
  const MpiSession* session = MpiSession::current();
  state.counters["ranks"] = session != nullptr ? session->size() : 1;
}
BENCHMARK(BM_MpiBatch)->Arg(8)->Arg(64)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

int main(int argc, char** argv) {
  MpiSession mpi(argc, argv);
  try {
    if (!mpi.is_root()) {
      (void)MpiBfe::serve(pagmo::problem{FixedCostProblem{}});
      return 0;
    }
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) {
      return 1;
    }
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
  } catch (const std::exception& error) {
    std::fprintf(stderr, "bench_mpi (rank %d): %s\n", mpi.rank(), error.what());
    return 1;
  }
}
