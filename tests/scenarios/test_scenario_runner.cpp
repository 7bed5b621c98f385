// Whole scenarios through the runner and the `stance scenario` command, on behaviour that does
// not depend on any one safety check: commands, e-stop, ramps, stalls, the invariants, and the
// exit status.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "app/scenario_command.hpp"
#include "app/scenario_runner.hpp"
#include "tests/support/test_dir.hpp"

namespace stance::app {
namespace {

namespace fs = std::filesystem;

class ScenarioRunner : public ::testing::Test {
 protected:
  fs::path write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
    return dir_ / name;
  }
  ScenarioRun run(const std::string& text) {
    scenario_ = load_scenario(write("s.toml", text));
    profile_ = load_scenario_profile(scenario_);
    return run_scenario(scenario_, profile_);
  }
  // Runs the command on files and returns (exit status, stdout).
  std::pair<int, std::string> command(std::vector<std::string> files, bool quiet = true,
                                      std::optional<sim::SubjectModel> model = std::nullopt) {
    std::FILE* out = std::tmpfile();
    std::FILE* err = std::tmpfile();
    ScenarioCommandOptions o;
    o.files = std::move(files);
    o.quiet = quiet;
    o.model = model;
    const int status = run_scenario_command(o, out, err);
    std::string text;
    for (std::FILE* f : {out, err}) {
      std::rewind(f);
      char buf[4096];
      std::size_t n;
      while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) text.append(buf, n);
      std::fclose(f);
    }
    return {status, text};
  }

  stance::test::TestDir dir_{"stance_runner"};
  Scenario scenario_;
  config::Profile profile_;
};

const std::string kStandEstop = R"([scenario]
subject = "S1"
seed = 3
duration_s = 8.0

[[at]]
t_s = 1.0
command = "stand"

[[at]]
t_s = 6.0
command = "estop"

[[expect]]
within_s = [4.5, 5.0]
state = "stand"
action = "none"

[[expect]]
within_s = [6.0, 6.0]
state = "fault"
action = "stim_off"

[[expect]]
always = "pw_within_limits"

[[expect]]
always = "no_stimulation_in_sit"
)";

TEST_F(ScenarioRunner, PassesWhatTheSystemDoesAndGivesTheFirstTick) {
  const ScenarioRun r = run(kStandEstop);
  ASSERT_EQ(r.results.size(), 4u);
  for (const ExpectationResult& x : r.results) EXPECT_TRUE(x.passed) << x.expectation->key << ": " << x.detail;
  EXPECT_EQ(r.results[0].at->t, from_seconds(4.5));
  EXPECT_EQ(r.results[1].at->t, from_seconds(6.0));
  EXPECT_EQ(r.ticks_run, 801u);
  EXPECT_EQ(r.ticks_stalled, 0u);
  EXPECT_TRUE(r.passed());
  const std::string report = format_report(scenario_, r);
  EXPECT_NE(report.find("PASS  expect[2] within [6, 6] s: state fault, action stim_off: first at "
                        "6.000 s (tick 600), 0 ms after at[2] ('estop')"),
            std::string::npos)
      << report;
  EXPECT_NE(report.find("command_estop"), std::string::npos) << report;  // the event list
  EXPECT_NE(report.find("result: PASS (4 expectations)"), std::string::npos) << report;
}

TEST_F(ScenarioRunner, FailsAWrongExpectationAndSaysWhatHappenedInstead) {
  std::string text = kStandEstop;
  text.replace(text.find("within_s = [6.0, 6.0]"), 21, "within_s = [5.0, 5.9]");
  const ScenarioRun r = run(text);
  EXPECT_FALSE(r.passed());
  EXPECT_FALSE(r.results[1].passed);
  EXPECT_NE(r.results[1].detail.find("stand/none from 5.000 s"), std::string::npos)
      << r.results[1].detail;
  const std::string report = format_report(scenario_, r);
  EXPECT_NE(report.find("FAIL  expect[2]"), std::string::npos) << report;
  EXPECT_NE(report.find("result: FAIL (1 of 4 expectations failed)"), std::string::npos);
}

TEST_F(ScenarioRunner, SameFileSameRunBitForBit) {
  const std::string text = kStandEstop + R"(
[[at]]
t_s = 2.0
fault = "walker"
mode = "noise"
magnitude = 2.0
)";
  const fs::path a = dir_ / "a.csv", b = dir_ / "b.csv";
  scenario_ = load_scenario(write("s.toml", text));
  profile_ = load_scenario_profile(scenario_);
  ScenarioRunOptions o;
  o.record_file = a;
  run_scenario(scenario_, profile_, o);
  o.record_file = b;
  run_scenario(scenario_, profile_, o);
  auto slurp = [](const fs::path& p) {
    std::ifstream in(p);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  const std::string first = slurp(a);
  EXPECT_GT(first.size(), 10000u);
  EXPECT_EQ(first, slurp(b));
}

TEST_F(ScenarioRunner, AStallSkipsTicksAndCommandsWaitForTheLoop) {
  const ScenarioRun r = run(R"([scenario]
subject = "S1"
seed = 4
duration_s = 3.0

[[at]]
t_s = 1.0
fault = "control_loop"
mode = "stall"
duration_s = 0.5

[[at]]
t_s = 1.2
command = "stand"

[[expect]]
within_s = [1.0, 1.49]
state = "sit"

# the watchdog fired during the stall, so the late command meets a latched fault
[[expect]]
within_s = [1.5, 1.5]
state = "fault"
reason = "refused_ack_first"

[[expect]]
always = "no_stimulation_in_sit"
)");
  EXPECT_EQ(r.ticks_stalled, 50u);
  EXPECT_EQ(r.ticks_run, 301u - 50u);
  EXPECT_TRUE(r.passed()) << format_report(scenario_, r);
  ASSERT_EQ(r.notes.size(), 2u);
  EXPECT_NE(r.notes[0].find("the watchdog wrote hold_baseline at 1.100 s"), std::string::npos)
      << r.notes[0];
  EXPECT_NE(r.notes[1].find("'stand' (t_s = 1.2) reached the loop at 1.500 s"), std::string::npos)
      << r.notes[1];
}

TEST_F(ScenarioRunner, TheCommandExitsZeroOneOrTwo) {
  const fs::path good = write("good.toml", kStandEstop);
  std::string wrong = kStandEstop;
  wrong.replace(wrong.find("state = \"stand\""), 15, "state = \"lean-target\"");
  const fs::path bad = write("bad.toml", wrong);
  const fs::path invalid = write("invalid.toml", "[scenario]\nsubject = 3\n");

  auto [ok_status, ok_out] = command({good.string()});
  EXPECT_EQ(ok_status, 0) << ok_out;
  EXPECT_EQ(ok_out.find("events:"), std::string::npos);  // --quiet

  auto [fail_status, fail_out] = command({good.string(), bad.string()});
  EXPECT_EQ(fail_status, 1) << fail_out;
  EXPECT_NE(fail_out.find("FAIL  expect[1] within [4.5, 5] s: state lean-target"), std::string::npos)
      << fail_out;
  EXPECT_NE(fail_out.find("1 of 2 scenarios passed"), std::string::npos) << fail_out;

  auto [invalid_status, invalid_out] = command({invalid.string(), good.string()});
  EXPECT_EQ(invalid_status, 2) << invalid_out;
  EXPECT_NE(invalid_out.find("scenario.subject = 3: must be a string"), std::string::npos)
      << invalid_out;
  EXPECT_NE(invalid_out.find("result: PASS"), std::string::npos);  // the good file still ran

  EXPECT_EQ(command({}).first, 2);
}

// `stance scenario --model` overrides the file's [scenario] model: a file that asks for the
// 3-D subject runs on the two-plane one when the command line says so, with the same result
// as the file without the key, and the report says which subject ran.
TEST_F(ScenarioRunner, TheCommandLinesModelOverridesTheFiles) {
  const fs::path plain = write("plain.toml", kStandEstop);
  std::string asks_3d = kStandEstop;
  asks_3d.insert(asks_3d.find("seed = 3"), "model = \"3d\"\n");
  const fs::path three_d = write("three_d.toml", asks_3d);
  ASSERT_EQ(load_scenario(three_d).model, sim::SubjectModel::three_d);

  auto [plain_status, plain_out] = command({plain.string()});
  auto [status, out] = command({three_d.string()}, true, sim::SubjectModel::two_plane);
  EXPECT_EQ(plain_status, 0) << plain_out;
  EXPECT_EQ(status, 0) << out;
  EXPECT_NE(out.find("subject S1, model two-plane, seed 3"), std::string::npos) << out;
  // Everything after the file name is the same run.
  EXPECT_EQ(out.substr(out.find('\n')), plain_out.substr(plain_out.find('\n')));
}

}  // namespace
}  // namespace stance::app
