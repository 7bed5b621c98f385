// Issue 13 "Bad input", end to end: an engine error in the 3-D subject during a run ends it as a
// fault of the simulated subject with the engine's message, never a crash, and the recording
// so far is kept. The shipped scenario config/scenarios/subject_engine_nan.toml (S1 standing on
// the 3-D subject, NaN written into its velocities at 6 s) is run as an operator runs it,
// `stance scenario --record`, in a process of its own so that a crash would show as one.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "app/recording_file.hpp"
#include "app/scenario_file.hpp"
#include "app/scenario_runner.hpp"
#include "config/load.hpp"
#include "tests/support/run_command.hpp"
#include "tests/support/test_dir.hpp"

namespace stance::app {
namespace {

namespace fs = std::filesystem;

const fs::path kScenario = fs::path(STANCE_SOURCE_DIR) / "config/scenarios/subject_engine_nan.toml";
constexpr double kFaultAtS = 6.0;  // the scenario's [[at]] subject_engine t_s
constexpr double kDurationS = 8.0;
constexpr double kTickS = 0.01;  // the control loop's period (100 Hz)

// What load_scenario says when it refuses `file`.
std::string refusal_of(const fs::path& file) {
  try {
    load_scenario(file);
  } catch (const config::ConfigError& e) {
    return e.what();
  }
  return "(accepted)";
}

bool has_flag(const std::string& active_flags, const std::string& flag) {
  return (";" + active_flags + ";").find(";" + flag + ";") != std::string::npos;
}

TEST(SubjectEngineFault, EndsTheRunAsASubjectFaultHandledAsLostSensorsAndKeepsTheRecording) {
  const stance::test::TestDir dir("stance_engine_fault");
  const fs::path csv = dir / "engine.csv";
  const test::CommandResult r = test::run_command(std::string(STANCE_EXE) + " scenario --quiet --record " +
                                                  csv.string() + " " + kScenario.string());
  // Exit status 0: the process exited by itself (no signal, no abort) and every expectation
  // of the file passed.
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("result: PASS"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("subject engine fault: MuJoCo: "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("subject FELL at 6.001 s: engine: MuJoCo: "), std::string::npos)
      << r.output;

  const Recording rec = Recording::load(csv);
  ASSERT_EQ(rec.sidecar().model, sim::SubjectModel::three_d);
  EXPECT_FALSE(rec.sidecar().mjcf.empty());

  // Every tick to the end is recorded, none lost: ticks 0..800 in order, at 10 ms each.
  const auto ticks = static_cast<std::size_t>(kDurationS / kTickS + 0.5) + 1;
  const std::vector<double>& tick = rec.numbers("tick");
  const std::vector<double>& t = rec.numbers("t_s");
  ASSERT_EQ(rec.rows(), ticks);
  for (std::size_t i = 0; i < ticks; ++i) {
    ASSERT_EQ(tick[i], static_cast<double>(i)) << "row " << i;
    ASSERT_NEAR(t[i], static_cast<double>(i) * kTickS, 1e-9) << "row " << i;
  }

  // The loop ends in the fault state, and entered it because the engine-fed sensors went
  // silent: 100 ms after the last sample each is stale (config/safety.toml: *_stale ->
  // hold_baseline), the same flags and action as when a sensor is lost.
  const std::vector<std::string>& state = rec.text("state");
  const std::vector<std::string>& action = rec.text("action");
  const std::vector<std::string>& flags = rec.text("active_flags");
  EXPECT_EQ(state.back(), "fault");
  std::size_t entered = ticks;
  for (std::size_t i = 0; i < ticks && entered == ticks; ++i) {
    if (state[i] == "fault") entered = i;
  }
  ASSERT_LT(entered, ticks);
  EXPECT_GE(t[entered], kFaultAtS);
  EXPECT_LE(t[entered], kFaultAtS + 0.15);
  for (std::size_t i = 0; i < entered; ++i) ASSERT_EQ(action[i], "none") << "t = " << t[i];
  for (const char* f : {"force_plate_left_stale", "force_plate_right_stale", "walker_stale",
                        "joint_sensors_stale"}) {
    EXPECT_TRUE(has_flag(flags[entered], f)) << f << " not in '" << flags[entered] << "'";
  }

  // The stimulator under the fault policy: from detection to the end every muscle holds its
  // erect baseline (the profile's p_norm_us): the feedback contribution is gone, nothing is
  // switched off under a standing subject.
  const config::Profile profile = config::load_profile_by_name("S1");
  for (std::size_t i = entered; i < ticks; ++i) {
    ASSERT_EQ(state[i], "fault") << "t = " << t[i];
    ASSERT_EQ(action[i], "hold_baseline") << "t = " << t[i];
    for (const config::Muscle& m : profile.muscles) {
      ASSERT_EQ(rec.numbers("pw_" + m.name)[i], m.p_norm_us) << m.name << " at t = " << t[i];
    }
  }
}

// Only the 3-D subject has an engine: a scenario asking to corrupt or to see an engine fault on
// another model is refused before anything runs, naming the key, whether the file says so or
// the command line overrides the file's model.
TEST(SubjectEngineFault, IsRefusedNamingTheKeyWhenTheModelIsNot3d) {
  const stance::test::TestDir dir("stance_engine_fault");
  std::ifstream in(kScenario);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string model_line = "model = \"3d\"\n";
  ASSERT_NE(text.find(model_line), std::string::npos);
  text.erase(text.find(model_line), model_line.size());
  const fs::path two_plane = dir / "two_plane.toml";
  std::ofstream(two_plane) << text;
  const std::string what = refusal_of(two_plane);
  EXPECT_NE(what.find("at[2].fault"), std::string::npos) << what;
  EXPECT_NE(what.find("model = \"3d\""), std::string::npos) << what;
  EXPECT_NE(what.find("expect[2].subject_fault"), std::string::npos) << what;

  const fs::path csv = dir / "never.csv";
  const test::CommandResult r = test::run_command(std::string(STANCE_EXE) +
                                                  " scenario --model two-plane --record " +
                                                  csv.string() + " " + kScenario.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("rejected; nothing was run"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("at[2].fault"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("this run's model is two-plane"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(csv)) << "a refused scenario must not start a recording";
}

// Rung 2 integrates only while standing (seated and in the transfers it is kinematic, and the
// rise's release replaces the engine's state): a fault whose onset falls before that is written
// when the subject first stands, never lost without a word.
TEST(SubjectEngineFault, AnOnsetWhileSeatedIsWrittenOnceTheSubjectStandsOrReportedAsNeverWritten) {
  const stance::test::TestDir dir("stance_engine_fault");
  const std::string header = R"([scenario]
subject = "S1"
model = "3d"
seed = 5
duration_s = 6.0

[[at]]
t_s = 0.5
fault = "subject_engine"
mode = "nan"

[[expect]]
always = "pw_within_limits"
)";
  const auto run = [&](const std::string& text) {
    std::ofstream(dir / "s.toml") << text;
    const Scenario scenario = load_scenario(dir / "s.toml");
    return run_scenario(scenario, load_scenario_profile(scenario));
  };
  const auto note_with = [](const ScenarioRun& r, const std::string& text) {
    for (const std::string& n : r.notes) {
      if (n.find(text) != std::string::npos) return n;
    }
    return std::string();
  };

  const ScenarioRun stood = run(header + "\n[[at]]\nt_s = 1.0\ncommand = \"stand\"\n");
  ASSERT_FALSE(stood.engine_fault.empty()) << "the corruption was lost during the rise";
  EXPECT_NE(stood.engine_fault.find("MuJoCo"), std::string::npos) << stood.engine_fault;
  const std::string written = note_with(stood, "written into the subject's engine state at ");
  ASSERT_FALSE(written.empty());
  // The 3 s rise from 1 s ends at 4 s: written then, not at the onset.
  const double at_s = std::stod(written.substr(written.rfind(" at ") + 4));
  EXPECT_GE(at_s, 4.0) << written;
  EXPECT_LT(at_s, 5.0) << written;
  EXPECT_TRUE(stood.fell);
  EXPECT_GE(stood.fell_at, from_seconds(at_s));

  const ScenarioRun seated = run(header);  // never told to stand
  EXPECT_TRUE(seated.engine_fault.empty()) << seated.engine_fault;
  EXPECT_FALSE(note_with(seated, "never written").empty()) << format_report(Scenario{}, seated);
}

}  // namespace
}  // namespace stance::app
