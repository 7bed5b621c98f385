// Loading a tune problem file: what is accepted, and every refusal names file, key, value and
// rule (issue 12, "Bad input").
#include <gtest/gtest.h>

#include "config/load.hpp"
#include "design/problem_file.hpp"
#include "tune_test_files.hpp"

namespace stance::design {
namespace {

using test::small_problem;
using test::write_text;

std::string refusal(const std::string& text) {
  const auto file = write_text("refused.toml", text);
  try {
    load_tune_problem(file);
  } catch (const config::ConfigError& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(ProblemFile, SmallProblemLoads) {
  const TuneProblem p = load_tune_problem(write_text("ok.toml", small_problem()));
  ASSERT_EQ(p.parameters.size(), 2u);
  EXPECT_EQ(p.parameters[0].name, "ml.kp");
  EXPECT_EQ(p.parameters[1].name, "ml.ki");
  EXPECT_DOUBLE_EQ(p.parameters[1].upper, 0.01);
  EXPECT_EQ(p.set.postures, std::vector<std::string>{"erect"});
  EXPECT_EQ(p.set.directions, std::vector<PullDirection>{PullDirection::ri});
  EXPECT_EQ(p.algorithm.name, "pso_gen");
  EXPECT_EQ(p.algorithm.budget, 12u);
}

TEST(ProblemFile, ShippedProblemsLoad) {
  for (const char* name : {"cop_S1.toml", "cop_S2.toml"}) {
    const TuneProblem p =
        load_tune_problem(std::filesystem::path(STANCE_SOURCE_DIR) / "config/problems" / name);
    EXPECT_EQ(p.set.postures.size(), 4u) << name;
    EXPECT_EQ(p.set.directions.size(), 4u) << name;
    EXPECT_EQ(p.set.trials, 3u) << name;
    EXPECT_EQ(p.parameters.size(), 8u) << name;
  }
}

TEST(ProblemFile, InvertedRangeIsRefused) {
  const std::string m = refusal(small_problem("[parameters.ml]\nkp = [0.004, 0.001]\n"));
  EXPECT_NE(m.find("refused.toml"), std::string::npos) << m;
  EXPECT_NE(m.find("parameters.ml.kp"), std::string::npos) << m;
  EXPECT_NE(m.find("inverted"), std::string::npos) << m;
}

TEST(ProblemFile, GainBeyondTheProfileLoadersLimitIsRefused) {
  const std::string m = refusal(small_problem("[parameters.ml]\nkp = [0.0, 0.2]\n"));
  EXPECT_NE(m.find("parameters.ml.kp"), std::string::npos) << m;
  EXPECT_NE(m.find("[0, 0.1]"), std::string::npos) << m;
  const std::string n = refusal(small_problem("[parameters.ap]\nn = [1.0, 8.0]\n"));
  EXPECT_NE(n.find("parameters.ap.n"), std::string::npos) << n;
  EXPECT_NE(n.find("[2, 20]"), std::string::npos) << n;
}

TEST(ProblemFile, UnknownParameterIsRefused) {
  const std::string m = refusal(small_problem("[parameters.ml]\nkx = [0.0, 0.01]\n"));
  EXPECT_NE(m.find("parameters.ml.kx"), std::string::npos) << m;
  EXPECT_NE(m.find("unknown key"), std::string::npos) << m;
}

TEST(ProblemFile, UnknownAlgorithmIsRefused) {
  const std::string m = refusal(small_problem(
      "[parameters.ml]\nkp = [0.0, 0.004]\n", "name = \"sga\"\npopulation = 4\nbudget = 12\n"));
  EXPECT_NE(m.find("algorithm.name"), std::string::npos) << m;
  EXPECT_NE(m.find("\"sga\""), std::string::npos) << m;
  EXPECT_NE(m.find("pso_gen, gaco"), std::string::npos) << m;
}

TEST(ProblemFile, ZeroBudgetIsRefused) {
  const std::string m = refusal(small_problem(
      "[parameters.ml]\nkp = [0.0, 0.004]\n", "name = \"pso_gen\"\npopulation = 4\nbudget = 0\n"));
  EXPECT_NE(m.find("algorithm.budget = 0"), std::string::npos) << m;
}

TEST(ProblemFile, TuningOnAReportSeedIsRefused) {
  const std::string m = refusal(small_problem("[parameters.ml]\nkp = [0.0, 0.004]\n",
                                              "name = \"pso_gen\"\npopulation = 4\nbudget = 12\n",
                                              "seeds = [7, 1]\nreport_seeds = [1, 2, 3]\n"));
  EXPECT_NE(m.find("evaluation.seeds = 1"), std::string::npos) << m;
  EXPECT_NE(m.find("report_seeds"), std::string::npos) << m;
}

TEST(ProblemFile, EveryProblemIsReportedInOnePass) {
  const std::string m = refusal(small_problem("[parameters.ml]\nkp = [0.004, 0.001]\nki = [0, 1]\n",
                                              "name = \"nope\"\npopulation = 4\nbudget = 0\n"));
  for (const char* key : {"parameters.ml.kp", "parameters.ml.ki", "algorithm.name", "algorithm.budget"}) {
    EXPECT_NE(m.find(key), std::string::npos) << key << "\n" << m;
  }
}

TEST(ProblemFile, UnknownPostureOfTheSubjectIsRefused) {
  TuneProblem p = load_tune_problem(write_text("ok.toml", small_problem()));
  p.set.postures = {"erect", "handstand"};
  const config::Profile s1 = config::load_profile_by_name("S1");
  try {
    check_against_profile(p, s1);
    FAIL() << "accepted";
  } catch (const config::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("\"handstand\""), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace stance::design
