// The stance executable as an operator runs it.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "tests/support/run_command.hpp"

namespace {

using Result = stance::test::CommandResult;

Result run(const std::string& args) {
  return stance::test::run_command(std::string(STANCE_EXE) + " " + args);
}

std::string slurp(const std::filesystem::path& f) {
  std::ifstream in(f, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::filesystem::path tmp(const std::string& name) {
  return std::filesystem::temp_directory_path() / ("stance_cli_" + name);
}

TEST(Cli, HelpNamesEveryRunOption) {
  const Result r = run("run --help");
  EXPECT_EQ(r.exit_code, 0);
  for (const char* opt : {"--subject", "--seed", "--duration", "--stimulation", "--no-walker",
                          "--paced", "--rt-priority", "--record", "--summary-json", "--commands",
                          "--interactive"}) {
    EXPECT_NE(r.output.find(opt), std::string::npos) << opt;
  }
}

TEST(Cli, CheckConfigPrintsTheProfile) {
  const Result r = run("check-config S1");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("r_gs"), std::string::npos);
}

TEST(Cli, BadProfileIsRejectedNamingTheKeyAndNothingRuns) {
  const auto dir = tmp("badprofile");
  std::filesystem::create_directories(dir);
  std::string text = slurp(std::string(STANCE_SOURCE_DIR) + "/config/subjects/S1.toml");
  const std::string from = "p_max_us = 36";
  ASSERT_NE(text.find(from), std::string::npos);
  text.replace(text.find(from), from.size(), "p_max_us = 999");
  std::ofstream(dir / "S1bad.toml") << text;
  const auto record = dir / "never.csv";
  std::filesystem::remove(record);
  const Result r = run("run --subject " + (dir / "S1bad.toml").string() + " --record " +
                       record.string() + " --duration 2");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("p_max_us"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("999"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(record)) << "a rejected profile must not start a session";
}

TEST(Cli, SameSeedWritesByteIdenticalCsv) {
  const auto a = tmp("a.csv"), b = tmp("b.csv");
  const std::string common = " --seed 4 --duration 20 --quiet --record ";
  ASSERT_EQ(run("run" + common + a.string()).exit_code, 0);
  ASSERT_EQ(run("run" + common + b.string()).exit_code, 0);
  const std::string sa = slurp(a);
  EXPECT_GT(sa.size(), 10000u);
  EXPECT_EQ(sa, slurp(b));
}

TEST(Cli, SummaryJsonHasTheDocumentedKeys) {
  const auto j = tmp("summary.json");
  const Result r = run("run --stimulation baseline --quiet --summary-json " + j.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string s = slurp(j);
  for (const char* k : {"\"stayed_upright\": true", "\"fell_at_s\": null", "\"cop_rms_mm\"",
                        "\"peak_cop_mm\"", "\"peak_walker_n\""}) {
    EXPECT_NE(s.find(k), std::string::npos) << k << " in " << s;
  }
}

TEST(Cli, NoStimulationNoWalkerReportsAFall) {
  const auto j = tmp("fall.json");
  const Result r =
      run("run --stimulation none --no-walker --duration 15 --quiet --summary-json " + j.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(slurp(j).find("\"stayed_upright\": false"), std::string::npos) << slurp(j);
}

TEST(Cli, BadOptionValuesAreRefused) {
  EXPECT_NE(run("run --stimulation maybe").exit_code, 0);
  const Result r = run("run --subject nobody");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("nobody"), std::string::npos) << r.output;
}

// A slowed bus clock is for an emulated rig's CAN session only: refused, named, elsewhere.
TEST(Cli, CanTimeScaleIsRefusedOutsideACanSession) {
  Result r = run("run --can-time-scale 0.5 --duration 1 --quiet --no-telemetry");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("--can-time-scale applies to --drivers can only"), std::string::npos) << r.output;
  r = run("run --drivers can --can-time-scale 0 --no-telemetry");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("--can-time-scale"), std::string::npos) << r.output;
}

// A paced run measures how late its ticks start and how long they take; --rt-priority runs
// the loop SCHED_FIFO with memory locked, and is refused where there is no real time.
TEST(Cli, PacedRunsReportTickTimingAndRtPriorityIsRefusedInLockStep) {
  Result r = run("run --rt-priority 10 --duration 1 --quiet --no-telemetry");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("--rt-priority needs a real-time run"), std::string::npos) << r.output;
  EXPECT_NE(run("run --paced --rt-priority 99 --duration 1 --quiet --no-telemetry").exit_code, 0)
      << "99 is the kernel's";

  const auto lockstep = tmp("lockstep.json");
  ASSERT_EQ(run("run --duration 1 --quiet --no-telemetry --summary-json " + lockstep.string()).exit_code, 0);
  EXPECT_NE(slurp(lockstep).find("\"timing\": null"), std::string::npos) << slurp(lockstep);

  const auto shared = tmp("paced.json");
  r = run("run --paced --duration 1 --quiet --no-telemetry --summary-json " + shared.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("tick start late  p50"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("time-shared"), std::string::npos) << r.output;
  const std::string s = slurp(shared);
  EXPECT_NE(s.find("\"ticks\": 101"), std::string::npos) << "0 to 1 s at 100 Hz: " << s;
  EXPECT_NE(s.find("\"rt_priority\": 0"), std::string::npos) << s;

  const auto fifo = tmp("fifo.json");
  r = run("run --paced --rt-priority 10 --duration 1 --quiet --no-telemetry --summary-json " +
          fifo.string());
  if (geteuid() != 0) {  // without the privilege: refused, naming what it needs
    EXPECT_NE(r.exit_code, 0);
    EXPECT_NE(r.output.find("CAP_"), std::string::npos) << r.output;
    return;
  }
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("SCHED_FIFO 10"), std::string::npos) << r.output;
  EXPECT_NE(slurp(fifo).find("\"rt_priority\": 10"), std::string::npos) << slurp(fifo);
}

TEST(Cli, CommandScriptErrorsNameTheLine) {
  const auto f = tmp("bad_script.txt");
  std::ofstream(f) << "1 stand\n2 levitate\n";
  const Result r = run("run --commands " + f.string());
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find(":2"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("levitate"), std::string::npos) << r.output;
}

// --model (issue 13, "Selection"). The two-plane subject is the default: naming it changes
// nothing, byte for byte, in the recording and the summary.
TEST(Cli, ModelTwoPlaneIsTheDefaultByteForByte) {
  const auto plain_csv = tmp("model_default.csv"), named_csv = tmp("model_two_plane.csv");
  const auto plain_json = tmp("model_default.json"), named_json = tmp("model_two_plane.json");
  const std::string common = "run --subject S1 --seed 1 --duration 6 --quiet --no-telemetry";
  ASSERT_EQ(run(common + " --record " + plain_csv.string() + " --summary-json " +
                plain_json.string()).exit_code, 0);
  const Result r = run(common + " --model two-plane --record " + named_csv.string() +
                       " --summary-json " + named_json.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string csv = slurp(plain_csv);
  EXPECT_GT(csv.size(), 10000u);
  EXPECT_EQ(csv, slurp(named_csv));
  EXPECT_EQ(slurp(plain_json), slurp(named_json));
  EXPECT_EQ(nlohmann::json::parse(slurp(named_json))["model"], "two-plane");
  for (const auto& csv_file : {plain_csv, named_csv}) {
    const auto sidecar = nlohmann::json::parse(slurp(csv_file.string() + ".json"));
    EXPECT_EQ(sidecar["model"], "two-plane");
    EXPECT_FALSE(sidecar.contains("mjcf")) << "rung 1's model is the code at this version";
  }
}

// A value that is not a subject model is a usage error on every simulating command (the exit
// code CLI11 gives a refused value, as for --stimulation maybe), naming the option and the
// values it takes; nothing starts.
TEST(Cli, ABadModelIsRefusedOnEveryCommandNamingTheOptionAndItsValues) {
  const auto record = tmp("never_model.csv");
  std::filesystem::remove(record);
  const auto scenario = std::string(STANCE_SOURCE_DIR) + "/config/scenarios/ack_after_cause_cleared.toml";
  ASSERT_TRUE(std::filesystem::exists(scenario)) << scenario;
  const int usage_error = run("run --stimulation maybe").exit_code;
  EXPECT_EQ(usage_error, 105);
  for (const std::string& args :
       {"run --model 2d --duration 1 --no-telemetry --record " + record.string(),
        std::string("trial --model 3D --postures erect --trials 1"),
        "scenario --model rung2 " + scenario}) {
    const Result r = run(args);
    EXPECT_EQ(r.exit_code, usage_error) << args << "\n" << r.output;
    EXPECT_NE(r.output.find("--model: '"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("allowed: two-plane (rung 1, default, fast) or 3d (rung 2: MuJoCo "
                            "musculoskeletal model)"),
              std::string::npos)
        << r.output;
  }
  EXPECT_FALSE(std::filesystem::exists(record)) << "a refused option must not start a session";
}

TEST(Cli, HelpOfEverySimulatingCommandNamesBothModels) {
  for (const char* command : {"run", "trial", "scenario"}) {
    const Result r = run(std::string(command) + " --help");
    EXPECT_EQ(r.exit_code, 0);
    EXPECT_NE(r.output.find("--model two-plane|3d"), std::string::npos) << command;
    EXPECT_NE(r.output.find("two-plane (rung 1, default, fast) or 3d (rung 2: MuJoCo "
                            "musculoskeletal model)"),
              std::string::npos)
        << command << ": " << r.output;
  }
}

// --model selects the simulated subject; a CAN session has none here, so it is refused before
// any interface is opened.
TEST(Cli, ModelIsRefusedWithCanDrivers) {
  const Result r = run("run --drivers can --can-if stance-no-such-if --model two-plane --no-telemetry");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("--model selects the simulated subject; with --drivers can"),
            std::string::npos)
      << r.output;
}

// 3d is one of the values: it reaches the subject factory (not a usage error), and a run that
// starts keeps the engine's model text beside its recording.
TEST(Cli, Model3dIsAcceptedAndARunKeepsItsEngineModel) {
  const auto csv = tmp("model_3d.csv");
  std::filesystem::remove(csv);
  std::filesystem::remove(csv.string() + ".json");
  const Result r =
      run("run --model 3d --duration 0.5 --quiet --no-telemetry --record " + csv.string());
  EXPECT_NE(r.exit_code, 105) << r.output;
  if (r.exit_code == 0) {
    const auto sidecar = nlohmann::json::parse(slurp(csv.string() + ".json"));
    EXPECT_EQ(sidecar["model"], "3d");
    ASSERT_TRUE(sidecar["mjcf"].is_string());
    EXPECT_NE(sidecar["mjcf"].get<std::string>().find("<mujoco"), std::string::npos);
  } else {
    EXPECT_FALSE(std::filesystem::exists(csv)) << "a subject that cannot be built starts nothing";
  }
}

TEST(Cli, TrialJsonSaysWhichModelRan) {
  const auto j = tmp("trial_model.json");
  const Result r = run("trial --model two-plane --postures erect --trials 1 --quiet --json " + j.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("Subject S1, model two-plane, seed 1"), std::string::npos) << r.output;
  EXPECT_EQ(nlohmann::json::parse(slurp(j))["model"], "two-plane");
}

}  // namespace
