// The tune's search path (tune_evolution + the thread-pool bfe) on a planted problem whose
// optimum the test knows, and its invariants: same seed -> same answer whatever the number of
// threads; an interrupted run resumed from its checkpoint ends exactly as an uninterrupted one.
#include <gtest/gtest.h>

#include <cmath>

#include <pagmo/problem.hpp>

#include "design/tune_bfe.hpp"
#include "design/tune_checkpoint.hpp"
#include "design/tune_evolution.hpp"
#include "tune_test_files.hpp"

namespace stance::design {
namespace {

// A shifted quadratic bowl in 3-D with its minimum 0.25 at c.
struct PlantedQuadratic {
  pagmo::vector_double fitness(const pagmo::vector_double& x) const {
    const double c[3] = {1.0, -2.0, 0.5};
    double s = 0.25;
    for (std::size_t i = 0; i < 3; ++i) s += (x[i] - c[i]) * (x[i] - c[i]);
    return {s};
  }
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const {
    return {{-5.0, -5.0, -5.0}, {5.0, 5.0, 5.0}};
  }
};

EvolutionResult run(const std::string& algorithm, std::size_t threads, std::size_t budget,
                    const std::filesystem::path& checkpoint = {},
                    const std::atomic<bool>* stop = nullptr,
                    std::function<void(const EvolutionProgress&)> progress = {}) {
  EvolutionOptions o;
  o.algorithm = algorithm;
  o.population = 16;
  o.budget = budget;
  o.seed = 42;
  o.checkpoint = checkpoint;
  o.identity = "planted quadratic";
  o.stop = stop;
  o.progress = std::move(progress);
  return evolve(pagmo::problem(PlantedQuadratic{}), pagmo::bfe(ThreadPoolBfe(threads)), o);
}

TEST(TuneEvolution, PsoFindsThePlantedOptimum) {
  const EvolutionResult r = run("pso_gen", 2, 1600);
  ASSERT_FALSE(r.interrupted);
  EXPECT_EQ(r.log.f.size(), 1600u);  // every evaluation went through the bfe
  const pagmo::vector_double& x = r.log.x[r.best_index];
  EXPECT_NEAR(x[0], 1.0, 0.05);
  EXPECT_NEAR(x[1], -2.0, 0.05);
  EXPECT_NEAR(x[2], 0.5, 0.05);
  EXPECT_LT(r.log.f[r.best_index], 0.25 + 5e-3);  // within ~0.07 of the optimum
}

TEST(TuneEvolution, GacoFindsThePlantedOptimum) {
  const EvolutionResult r = run("gaco", 2, 1600);
  const pagmo::vector_double& x = r.log.x[r.best_index];
  EXPECT_LT(r.log.f[r.best_index], 0.25 + 1e-2);
  EXPECT_NEAR(x[0], 1.0, 0.1);
  EXPECT_NEAR(x[1], -2.0, 0.1);
}

TEST(TuneEvolution, SameSeedSameAnswerWithOneOrThreeThreads) {
  const EvolutionResult one = run("pso_gen", 1, 320);
  const EvolutionResult three = run("pso_gen", 3, 320);
  EXPECT_EQ(one.log.x, three.log.x);  // bit for bit, every evaluation in order
  EXPECT_EQ(one.log.f, three.log.f);
}

TEST(TuneEvolution, BudgetStopsBeforeAGenerationWouldExceedIt) {
  const EvolutionResult r = run("pso_gen", 1, 16 * 5 + 7);
  EXPECT_EQ(r.log.f.size(), 16u * 5);
  EXPECT_EQ(r.generations, 4u);
}

TEST(TuneEvolution, InterruptedRunResumesToTheUninterruptedAnswer) {
  const auto ckpt = test::temp_path("quadratic.ckpt");
  std::filesystem::remove(ckpt);
  const EvolutionResult whole = run("pso_gen", 2, 480);

  // Stop after the third generation's checkpoint, as SIGINT would.
  std::atomic<bool> stop{false};
  const EvolutionResult cut = run("pso_gen", 2, 480, ckpt, &stop, [&](const EvolutionProgress& p) {
    if (p.generation == 3) stop.store(true);
  });
  ASSERT_TRUE(cut.interrupted);
  EXPECT_EQ(cut.generations, 3u);
  ASSERT_TRUE(std::filesystem::exists(ckpt));
  EXPECT_EQ(read_checkpoint(ckpt)->generation, 3u);

  const EvolutionResult resumed = run("pso_gen", 1, 480, ckpt);
  EXPECT_TRUE(resumed.resumed);
  EXPECT_FALSE(resumed.interrupted);
  EXPECT_EQ(resumed.log.x, whole.log.x);
  EXPECT_EQ(resumed.log.f, whole.log.f);
  EXPECT_EQ(resumed.best_index, whole.best_index);
  std::filesystem::remove(ckpt);
}

TEST(TuneEvolution, ACheckpointOfAnotherTuneIsRefused) {
  const auto ckpt = test::temp_path("other.ckpt");
  Checkpoint c;
  c.identity = "something else";
  c.population_x = {{0.0, 0.0, 0.0}};
  c.population_f = {1.0};
  write_checkpoint(ckpt, c);
  EXPECT_THROW(run("pso_gen", 1, 64, ckpt), std::runtime_error);
  std::filesystem::remove(ckpt);
}

TEST(TuneEvolution, AStopDuringABatchAbandonsItWithoutAResult) {
  std::atomic<bool> stop{true};
  EvolutionOptions o;
  o.population = 8;
  o.budget = 64;
  o.stop = &stop;
  const EvolutionResult r =
      evolve(pagmo::problem(PlantedQuadratic{}), pagmo::bfe(ThreadPoolBfe(2, &stop)), o);
  EXPECT_TRUE(r.interrupted);
  EXPECT_TRUE(r.log.f.empty());
}

}  // namespace
}  // namespace stance::design
