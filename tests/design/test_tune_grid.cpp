// Issue 12 §3's planted sub-problem: ML kp and ki of S1 on one posture and one direction, a
// few pulls. A coarse grid of the same objective finds the region of the optimum; the tuner,
// through the same pagmo problem and bfe path as `stance-design tune`, must do no worse.
#include <gtest/gtest.h>

#include <pagmo/problem.hpp>

#include "config/load.hpp"
#include "design/tune_bfe.hpp"
#include "design/tune_evolution.hpp"
#include "design/tune_problem.hpp"
#include "tune_test_files.hpp"

namespace stance::design {
namespace {

TEST(TuneGrid, TunerIsNoWorseThanACoarseGridOnTheTwoGainSubProblem) {
  auto context = std::make_shared<CopTuningContext>();
  context->profile = config::load_profile_by_name("S1");
  context->problem = load_tune_problem(test::write_text("grid.toml", test::small_problem()));
  context->baseline = measure_baseline(context->profile, context->problem.set);
  const pagmo::problem problem{CopTuningProblem(context)};
  const pagmo::bfe bfe{ThreadPoolBfe(0)};

  // 6 x 6 grid over the bounds, evaluated through the same bfe in one batch.
  constexpr int kSteps = 6;
  const auto& p = context->problem.parameters;
  pagmo::vector_double dvs;
  for (int i = 0; i < kSteps; ++i) {
    for (int j = 0; j < kSteps; ++j) {
      dvs.push_back(p[0].lower + (p[0].upper - p[0].lower) * i / (kSteps - 1));
      dvs.push_back(p[1].lower + (p[1].upper - p[1].lower) * j / (kSteps - 1));
    }
  }
  const pagmo::vector_double grid = bfe(problem, dvs);
  const double grid_best = *std::min_element(grid.begin(), grid.end());
  ASSERT_TRUE(is_feasible(grid_best)) << "the grid found no feasible gains";

  EvolutionOptions o;
  o.algorithm = "pso_gen";
  o.population = 8;
  o.budget = 64;
  o.seed = 3;
  const EvolutionResult r = evolve(problem, bfe, o);
  const double tuned = r.log.f[r.best_index];
  EXPECT_LE(tuned, grid_best * 1.01) << "tuner " << tuned << " vs grid " << grid_best;
  const auto grid_at = static_cast<std::size_t>(std::min_element(grid.begin(), grid.end()) - grid.begin());
  std::printf("grid best %.4f mm at ml.kp %.4g ml.ki %.4g over %d points; tuner %.4f mm at %.4g %.4g in %zu evaluations\n",
              grid_best, dvs[2 * grid_at], dvs[2 * grid_at + 1], kSteps * kSteps, tuned,
              r.log.x[r.best_index][0], r.log.x[r.best_index][1], r.log.f.size());
}

}  // namespace
}  // namespace stance::design
