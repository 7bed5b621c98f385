// The CoP-controller objective on a short evaluation set: the plan it runs is the feedback
// half of seed 001's protocol restricted to the set, the three objectives are what the issue
// defines, and a candidate that doubles the quiet sway or falls is infeasible and penalised.
#include <gtest/gtest.h>

#include "config/load.hpp"
#include "design/cop_objective.hpp"
#include "design/tune_problem.hpp"
#include "tune_test_files.hpp"

namespace stance::design {
namespace {

struct CopObjective : ::testing::Test {
  static void SetUpTestSuite() {
    profile = new config::Profile(config::load_profile_by_name("S1"));
    problem = new TuneProblem(load_tune_problem(test::write_text("objective.toml", test::small_problem())));
    baseline = new QuietBaseline(measure_baseline(*profile, problem->set));
  }
  static void TearDownTestSuite() {
    delete profile;
    delete problem;
    delete baseline;
  }
  static config::Profile* profile;
  static TuneProblem* problem;
  static QuietBaseline* baseline;
};
config::Profile* CopObjective::profile = nullptr;
TuneProblem* CopObjective::problem = nullptr;
QuietBaseline* CopObjective::baseline = nullptr;

TEST_F(CopObjective, PlanIsTheFeedbackHalfRestrictedToTheSet) {
  EvaluationSet set = problem->set;
  set.directions = {PullDirection::ri, PullDirection::le};
  set.trials = 2;
  set.seeds = {1001, 1002};
  const auto plans = evaluation_plans(*profile, set, protocol::Condition::feedback);
  ASSERT_EQ(plans.size(), 2u);
  for (const protocol::ProtocolPlan& plan : plans) {
    ASSERT_EQ(plan.trials.size(), 2u);
    for (const protocol::PlannedTrial& t : plan.trials) {
      EXPECT_EQ(t.condition, protocol::Condition::feedback);
      EXPECT_EQ(t.posture, "erect");
      ASSERT_EQ(t.pulls.size(), 4u);  // 2 directions x 2 pulls
      for (std::size_t k = 0; k < t.pulls.size(); ++k) {
        EXPECT_EQ(t.pulls[k].index_in_trial, k);
        EXPECT_TRUE(t.pulls[k].direction == PullDirection::ri || t.pulls[k].direction == PullDirection::le);
      }
    }
  }
  EXPECT_EQ(plans[0].seed, 1001u);
  EXPECT_EQ(plans[1].seed, 1002u);
}

TEST_F(CopObjective, BaselineQuietSwayIsMeasuredPerPosture) {
  ASSERT_EQ(baseline->quiet_cop_rms_mm.count("erect"), 1u);
  EXPECT_GT(baseline->quiet_cop_rms_mm.at("erect"), 0.0);
}

TEST_F(CopObjective, ObjectivesAreTheMeansTheIssueDefines) {
  const config::Profile table3 = with_parameters(*profile, problem->parameters,
                                                 {profile->gains_ml.kp, profile->gains_ml.ki});
  EXPECT_EQ(table3.gains_ml.kp, profile->gains_ml.kp);
  ObjectiveSpec o = problem->objective;
  o.kind = ObjectiveKind::weighted;
  o.weighted_ue = 10.0;
  o.weighted_cop = 0.5;
  const Evaluation e = evaluate_candidate(table3, problem->set, o, *baseline);
  ASSERT_TRUE(e.feasible) << e.falls << " falls, " << e.unsettled << " unsettled, " << e.noisy_trials;
  EXPECT_EQ(e.cycles, 2u);
  EXPECT_GT(e.ue, 0.0);
  EXPECT_GT(e.cop, 0.0);
  EXPECT_DOUBLE_EQ(e.objective, 10.0 * e.ue + 0.5 * e.cop);
  EXPECT_DOUBLE_EQ(e.fitness, e.objective);
  o.kind = ObjectiveKind::ue;
  EXPECT_DOUBLE_EQ(evaluate_candidate(table3, problem->set, o, *baseline).fitness, e.ue);
  // Same candidate, same seed: the same number, bit for bit.
  o.kind = ObjectiveKind::cop;
  EXPECT_EQ(evaluate_candidate(table3, problem->set, o, *baseline).fitness, e.cop);
}

TEST_F(CopObjective, OscillatingGainsAreInfeasibleAndPenalised) {
  const config::Profile hot = with_parameters(*profile, problem->parameters, {0.004, 0.01});
  const Evaluation e = evaluate_candidate(hot, problem->set, problem->objective, *baseline);
  EXPECT_FALSE(e.feasible);
  EXPECT_GT(e.falls + e.unsettled + e.noisy_trials, 0u);
  EXPECT_GE(e.fitness, kInfeasiblePenalty);
  EXPECT_FALSE(is_feasible(e.fitness));
}

}  // namespace
}  // namespace stance::design
