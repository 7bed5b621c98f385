// `stance-design tune` as a user runs it, on a short evaluation set (S1 erect, two RI pulls):
// refusals (exit 2, a message naming the problem, no output file), the tuned profile and its
// provenance, the same answer with 1 or 2 threads, checkpoint resume, SIGINT.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <regex>
#include <cstdio>
#include <thread>

#include "config/load.hpp"
#include "config/model_bounds.hpp"
#include "tests/support/run_command.hpp"
#include "tune_test_files.hpp"

namespace stance::design {
namespace {

using test::slurp;
using test::small_problem;
using test::temp_path;
using test::write_text;

using Result = ::stance::test::CommandResult;

Result run(const std::string& args) {
  return ::stance::test::run_command(std::string(STANCE_DESIGN_EXE) + " " + args);
}

std::string tune_args(const std::filesystem::path& problem, const std::filesystem::path& out,
                      const std::string& extra = "", const std::string& subject = "S1") {
  return "tune --subject " + subject + " --problem " + problem.string() + " --out " + out.string() +
         " " + extra;
}

void expect_refused(const std::string& name, const std::string& problem_text,
                    const std::string& extra, const std::string& expected,
                    const std::string& subject = "S1") {
  const auto problem = write_text(name + ".toml", problem_text);
  const auto out = temp_path(name + "_out.toml");
  std::filesystem::remove(out);
  const Result r = run(tune_args(problem, out, extra, subject));
  EXPECT_EQ(r.exit_code, 2) << name << ": " << r.output;
  EXPECT_NE(r.output.find(expected), std::string::npos) << name << ": " << r.output;
  EXPECT_FALSE(std::filesystem::exists(out)) << name;
}

TEST(TuneCli, BadInputIsRefusedWithExitCode2AndNothingWritten) {
  expect_refused("inverted", small_problem("[parameters.ml]\nkp = [0.004, 0.001]\n"), "",
                 "parameters.ml.kp = [0.004, 0.001]: lower bound must be below upper bound");
  expect_refused("out_of_bounds", small_problem("[parameters.ap]\nki = [0.0, 0.5]\n"), "",
                 "parameters.ap.ki");
  expect_refused("unknown_parameter", small_problem("[parameters.ml]\ngain = [0.0, 0.01]\n"), "",
                 "parameters.ml.gain");
  expect_refused("unknown_algorithm",
                 small_problem("[parameters.ml]\nkp = [0.0, 0.004]\n", "name = \"appspack\"\npopulation = 4\nbudget = 12\n"),
                 "", "algorithm.name = \"appspack\": unknown algorithm");
  expect_refused("budget_zero",
                 small_problem("[parameters.ml]\nkp = [0.0, 0.004]\n", "name = \"pso_gen\"\npopulation = 4\nbudget = 0\n"),
                 "", "algorithm.budget = 0");
  expect_refused("budget_option_zero", small_problem(), "--budget 0", "--budget 0");
  expect_refused("bad_model", small_problem(), "--model 3-d",
                 "--model: '3-d' is not a simulated subject model; allowed: two-plane (rung 1, "
                 "default, fast) or 3d (rung 2: MuJoCo musculoskeletal model)");
  expect_refused("budget_below_population", small_problem(), "--budget 3", "at least the population");
  expect_refused("report_seed",
                 small_problem("[parameters.ml]\nkp = [0.0, 0.004]\n", "name = \"pso_gen\"\npopulation = 4\nbudget = 12\n",
                               "seeds = [2]\nreport_seeds = [1, 2, 3]\n"),
                 "", "evaluation.seeds = 2: must differ from evaluation.report_seeds");
  expect_refused("unknown_posture",
                 test::small_problem().replace(test::small_problem().find("[\"erect\"]"), 9, "[\"squat\"]"),
                 "", "\"squat\": is not a posture of subject S1");
  {
    const Result r = run(tune_args(write_text("nodir.toml", small_problem()), "/nonexistent-dir/out.toml"));
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("directory /nonexistent-dir does not exist"), std::string::npos) << r.output;
  }
  expect_refused("empty_file", "", "", "parameters = (missing): required table");
  const auto out = temp_path("missing_out.toml");
  const Result missing = run(tune_args(temp_path("no_such_problem.toml"), out));
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.output.find("no_such_problem.toml: (file) = (missing): no such problem file"), std::string::npos)
      << missing.output;
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(TuneCli, ASubjectThatCannotStandAtBaselineIsRefused) {
  // S1 with every baseline pulse width at 0: it cannot stand open loop.
  std::string s1 = slurp(std::filesystem::path(STANCE_SOURCE_DIR) / "config/subjects/S1.toml");
  s1 = std::regex_replace(s1, std::regex(R"((\n(lean_)?p_norm_us *= *)[0-9]+)"), "$010");
  const auto weak = write_text("weak.toml", s1);
  expect_refused("weak_subject", small_problem(),
                 "--limits " + std::string(STANCE_SOURCE_DIR) + "/config/limits.toml",
                 "falls at baseline in posture 'erect'", weak.string());
}

TEST(TuneCli, WritesALoadableTunedProfileWithProvenanceAndConvergence) {
  const auto problem = write_text("ok.toml", small_problem());
  const auto out = temp_path("tuned.toml");
  const auto csv = temp_path("tuned.csv");
  std::filesystem::remove(out);
  const Result r = run(tune_args(problem, out, "--convergence " + csv.string()));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const config::Profile tuned = config::load_profile_by_name(out.string(),
      std::filesystem::path(STANCE_SOURCE_DIR) / "config/limits.toml");
  ASSERT_TRUE(tuned.provenance.has_value());
  std::map<std::string, std::string> prov(tuned.provenance->entries.begin(), tuned.provenance->entries.end());
  for (const char* key : {"problem_file", "problem_sha256", "objective", "objective_value", "algorithm",
                          "seed", "budget", "evaluations", "date", "command_line"}) {
    EXPECT_EQ(prov.count(key), 1u) << key;
  }
  EXPECT_EQ(prov["evaluations"], "12");
  EXPECT_EQ(prov["model"], "\"two-plane\"");  // the simulated subject tuned on (--model)
  // The CSV: a header and one row per evaluation; the profile's gains are its best feasible row.
  const std::string text = slurp(csv);
  std::istringstream lines(text);
  std::string line;
  std::getline(lines, line);
  EXPECT_EQ(line, "evaluation,ml.kp,ml.ki,objective,feasible");
  double best = 1e300, best_kp = 0, best_ki = 0;
  std::size_t rows = 0;
  while (std::getline(lines, line)) {
    ++rows;
    double e = 0, kp = 0, ki = 0, f = 0;
    char feasible[8] = {};
    ASSERT_EQ(std::sscanf(line.c_str(), "%lf,%lf,%lf,%lf,%7s", &e, &kp, &ki, &f, feasible), 5) << line;
    EXPECT_EQ(std::string(feasible) == "true", f < 1000.0) << line;
    if (f < best) best = f, best_kp = kp, best_ki = ki;
  }
  EXPECT_EQ(rows, 12u);
  EXPECT_LT(best, 1000.0);
  EXPECT_DOUBLE_EQ(tuned.gains_ml.kp, best_kp);
  EXPECT_DOUBLE_EQ(tuned.gains_ml.ki, best_ki);
  const config::Profile s1 = config::load_profile_by_name("S1");
  EXPECT_EQ(tuned.gains_ap.kp, s1.gains_ap.kp);  // what was not searched stays
  EXPECT_EQ(tuned.gains_ml.kd, s1.gains_ml.kd);
}

TEST(TuneCli, TheStiffestArmsOfTheModelBoundsAreTunedWithAndWrittenIntoTheResult) {
  const auto problem = write_text("arms.toml", small_problem());
  const auto out = temp_path("tuned_stiff.toml");
  std::filesystem::remove(out);
  const Result r = run(tune_args(problem, out, "--arms stiffest"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const config::Profile tuned = config::load_profile_by_name(out.string(),
      std::filesystem::path(STANCE_SOURCE_DIR) / "config/limits.toml");
  const config::ModelBounds bounds = config::load_model_bounds(
      std::filesystem::path(STANCE_SOURCE_DIR) / "config/model_bounds.toml");
  EXPECT_EQ(tuned.upper_extremity, bounds.stiffest_upper_extremity());
  EXPECT_NE(tuned.upper_extremity, config::UpperExtremityModel{});
  std::map<std::string, std::string> prov(tuned.provenance->entries.begin(), tuned.provenance->entries.end());
  EXPECT_EQ(prov["arms"], "\"stiffest\"");

  // The default run writes no arm model: the result keeps the profile's.
  const auto plain = temp_path("tuned_plain.toml");
  std::filesystem::remove(plain);
  ASSERT_EQ(run(tune_args(problem, plain)).exit_code, 0);
  EXPECT_EQ(config::load_profile_by_name(plain.string(),
                std::filesystem::path(STANCE_SOURCE_DIR) / "config/limits.toml").upper_extremity,
            config::UpperExtremityModel{});
  // The arms were really simulated: the same search on the same set scores otherwise.
  const config::Profile plain_tuned = config::load_profile_by_name(plain.string(),
      std::filesystem::path(STANCE_SOURCE_DIR) / "config/limits.toml");
  std::map<std::string, std::string> plain_prov(plain_tuned.provenance->entries.begin(),
                                                plain_tuned.provenance->entries.end());
  EXPECT_NE(prov["objective_value"], plain_prov["objective_value"]);
  EXPECT_EQ(plain_prov["arms"], "\"profile\"");
}

// --model (issue 13): two-plane is the default, evaluation for evaluation; every simulating
// subcommand's help names both subjects, and identify's says it replays on rung 1 only.
TEST(TuneCli, ModelTwoPlaneIsTheDefaultEvaluationForEvaluation) {
  const auto problem = write_text("model.toml", small_problem());
  const auto plain = temp_path("model_plain.csv"), named = temp_path("model_named.csv");
  ASSERT_EQ(run(tune_args(problem, temp_path("model_plain.toml"), "--convergence " + plain.string())).exit_code, 0);
  const Result r = run(tune_args(problem, temp_path("model_named.toml"),
                                 "--model two-plane --convergence " + named.string()));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_FALSE(slurp(plain).empty());
  EXPECT_EQ(slurp(plain), slurp(named));
}

TEST(TuneCli, HelpSaysWhichSimulatedSubjectsEachSubcommandRuns) {
  for (const char* command : {"tune", "calibrate-baseline"}) {
    const Result r = run(std::string(command) + " --help");
    EXPECT_EQ(r.exit_code, 0) << command;
    EXPECT_NE(r.output.find("--model two-plane|3d"), std::string::npos) << command << r.output;
    EXPECT_NE(r.output.find("two-plane (rung 1, default, fast) or 3d (rung 2: MuJoCo "
                            "musculoskeletal model)"),
              std::string::npos)
        << command << ": " << r.output;
  }
  const Result identify = run("identify --help");
  EXPECT_EQ(identify.output.find("--model"), std::string::npos) << identify.output;
  EXPECT_NE(identify.output.find("The replay runs the two-plane subject (rung 1) only"),
            std::string::npos)
      << identify.output;
}

TEST(TuneCli, OneOrTwoThreadsGiveTheSameAnswer) {
  const auto problem = write_text("threads.toml", small_problem());
  const auto csv1 = temp_path("threads1.csv"), csv2 = temp_path("threads2.csv");
  ASSERT_EQ(run(tune_args(problem, temp_path("threads1.toml"), "--threads 1 --convergence " + csv1.string())).exit_code, 0);
  ASSERT_EQ(run(tune_args(problem, temp_path("threads2.toml"), "--threads 2 --convergence " + csv2.string())).exit_code, 0);
  EXPECT_EQ(slurp(csv1), slurp(csv2));
  EXPECT_FALSE(slurp(csv1).empty());
}

TEST(TuneCli, AShorterRunResumedWithTheFullBudgetEqualsTheFullRun) {
  const auto problem = write_text("resume.toml", small_problem());
  const auto ckpt = temp_path("resume.ckpt");
  const auto full = temp_path("resume_full.csv"), resumed = temp_path("resume_resumed.csv");
  std::filesystem::remove(ckpt);
  ASSERT_EQ(run(tune_args(problem, temp_path("resume_full.toml"), "--budget 16 --convergence " + full.string())).exit_code, 0);
  ASSERT_EQ(run(tune_args(problem, temp_path("resume_part.toml"), "--budget 8 --checkpoint " + ckpt.string())).exit_code, 0);
  ASSERT_TRUE(std::filesystem::exists(ckpt));
  const Result r = run(tune_args(problem, temp_path("resume_rest.toml"),
                                 "--budget 16 --checkpoint " + ckpt.string() + " --convergence " + resumed.string()));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(slurp(full), slurp(resumed));
  // Another seed is another tune: its checkpoint is refused, nothing written.
  const auto other = temp_path("resume_other.toml");
  std::filesystem::remove(other);
  const Result o = run(tune_args(problem, other, "--seed 9 --checkpoint " + ckpt.string()));
  EXPECT_EQ(o.exit_code, 2) << o.output;
  EXPECT_NE(o.output.find("checkpoint of another tune"), std::string::npos) << o.output;
  EXPECT_FALSE(std::filesystem::exists(other));
  std::filesystem::remove(ckpt);
}

TEST(TuneCli, SigintLeavesTheCheckpointWritesNoResultAndExits130) {
  const auto problem = write_text("sigint.toml", small_problem());
  const auto ckpt = temp_path("sigint.ckpt"), out = temp_path("sigint_out.toml"), log = temp_path("sigint.log");
  std::filesystem::remove(ckpt);
  std::filesystem::remove(out);
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(fd, 1);
    dup2(fd, 2);
    const std::string p = problem.string(), o = out.string(), c = ckpt.string();
    execl(STANCE_DESIGN_EXE, STANCE_DESIGN_EXE, "tune", "--subject", "S1", "--problem", p.c_str(),
          "--out", o.c_str(), "--checkpoint", c.c_str(), "--budget", "400", "--threads", "1",
          static_cast<char*>(nullptr));
    _exit(127);
  }
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (!std::filesystem::exists(ckpt) && std::chrono::steady_clock::now() < give_up) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ASSERT_TRUE(std::filesystem::exists(ckpt));
  kill(pid, SIGINT);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130) << slurp(log);
  EXPECT_NE(slurp(log).find("interrupted: no result written"), std::string::npos) << slurp(log);
  EXPECT_FALSE(std::filesystem::exists(out));
  EXPECT_TRUE(std::filesystem::exists(ckpt));
  std::filesystem::remove(ckpt);
}

}  // namespace
}  // namespace stance::design
