// Scenario files are validated like config: every problem names the file, the key, the value
// and the rule, and all of a file's problems come out together.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "app/scenario_file.hpp"
#include "tests/support/test_dir.hpp"

namespace stance::app {
namespace {

namespace fs = std::filesystem;

class ScenarioFile : public ::testing::Test {
 protected:
  fs::path write(const std::string& text, const std::string& name = "s.toml") {
    const fs::path p = dir_ / name;
    std::ofstream(p) << text;
    return p;
  }
  // The problems of a file that must be rejected.
  std::vector<config::ConfigProblem> problems(const std::string& text) {
    const fs::path p = write(text);
    try {
      load_scenario(p);
    } catch (const config::ConfigError& e) {
      for (const auto& pr : e.problems()) EXPECT_EQ(pr.file, p.string());
      return e.problems();
    }
    ADD_FAILURE() << "accepted:\n" << text;
    return {};
  }
  static const config::ConfigProblem* find(const std::vector<config::ConfigProblem>& ps,
                                           const std::string& key) {
    for (const auto& p : ps) {
      if (p.key == key) return &p;
    }
    return nullptr;
  }

  stance::test::TestDir dir_{"stance_scenario"};
};

const std::string kHeader = R"([scenario]
subject = "S1"
seed = 7
duration_s = 30.0
)";

TEST_F(ScenarioFile, TheIssueExampleLoads) {
  const fs::path p = write(kHeader + R"(
[[at]]
t_s = 12.0
fault = "force_plate.left"
mode = "stuck"

[[at]]
t_s = 1.0
command = "stand"

[[at]]
t_s = 20.0
command = "pull FO 3"

[[expect]]
within_s = [12.0, 12.2]
state = "fault"
action = "hold_baseline"

[[expect]]
always = "pw_within_limits"
)");
  const Scenario s = load_scenario(p);
  EXPECT_EQ(s.subject, "S1");
  EXPECT_EQ(s.seed, 7u);
  EXPECT_EQ(s.duration, from_seconds(30.0));
  ASSERT_EQ(s.events.size(), 3u);
  // Sorted by time; keys keep the file's numbering.
  EXPECT_EQ(s.events[0].key, "at[2]");
  ASSERT_TRUE(s.events[0].command);
  EXPECT_EQ(s.events[0].command->kind, states::Command::Kind::stand);
  ASSERT_TRUE(s.events[1].fault);
  EXPECT_EQ(s.events[1].fault->target.device, sim::faults::TargetDevice::force_plate_left);
  EXPECT_EQ(s.events[1].fault->mode, sim::faults::Mode::stuck);
  EXPECT_EQ(s.events[1].fault->onset, from_seconds(12.0));
  EXPECT_FALSE(s.events[1].fault->duration);
  EXPECT_EQ(s.events[2].command->kind, states::Command::Kind::pull);
  EXPECT_DOUBLE_EQ(s.events[2].command->pct_bw, 3.0);
  ASSERT_EQ(s.expectations.size(), 2u);
  EXPECT_TRUE(s.expectations[0].within);
  EXPECT_EQ(s.expectations[0].state, states::State::fault);
  EXPECT_EQ(s.expectations[0].action, safety::FaultAction::hold_baseline);
  EXPECT_EQ(s.expectations[0].to, from_seconds(12.2));
  EXPECT_FALSE(s.expectations[1].within);
  EXPECT_EQ(s.expectations[1].invariant, Invariant::pw_within_limits);
  EXPECT_EQ(s.faults().size(), 1u);
}

TEST_F(ScenarioFile, UnknownKeysAndBadValuesAreAllReported) {
  const auto ps = problems(R"([scenario]
subject = "S1"
seed = -3
duration_s = 0
colour = "red"

[[at]]
t_s = 40.0
command = "jump"

[[at]]
t_s = 2.0
fault = "force_plate.middle"
mode = "stuck"

[[at]]
t_s = 3.0
fault = "walker"
mode = "melt"

[[at]]
t_s = 4.0
fault = "walker"
mode = "noise"
speed = 2

[[expect]]
always = "be_nice"

[[expect]]
within_s = [5.0, 4.0]
state = "flying"
action = "panic"
)");
  struct Want {
    std::string key, value, rule_part;
  };
  const Want wants[] = {
      {"scenario.seed", "-3", ">= 0"},
      {"scenario.duration_s", "0", "(0, 3600]"},
      {"scenario.colour", "\"red\"", "unknown key"},
      {"at[1].command", "\"jump\"", "unknown command"},
      {"at[2].fault", "\"force_plate.middle\"", "unknown fault target"},
      {"at[3].mode", "\"melt\"", "walker accepts: off | stuck"},
      {"at[4].speed", "2", "unknown key"},
      {"expect[1].always", "\"be_nice\"", "pw_within_limits"},
      {"expect[2].within_s", "[5.0, 4.0]", "t0 must not be after t1"},
      {"expect[2].state", "\"flying\"", "lean-target"},
      {"expect[2].action", "\"panic\"", "hold_baseline"},
  };
  for (const Want& w : wants) {
    const config::ConfigProblem* p = find(ps, w.key);
    ASSERT_NE(p, nullptr) << "no problem reported for " << w.key;
    EXPECT_EQ(p->value, w.value) << w.key;
    EXPECT_NE(p->rule.find(w.rule_part), std::string::npos) << w.key << ": " << p->rule;
  }
  // at[1]'s time is checked against duration_s only when duration_s is valid.
  EXPECT_EQ(find(ps, "at[1].t_s"), nullptr);
}

TEST_F(ScenarioFile, FaultParametersFollowTheModeRules) {
  const auto ps = problems(kHeader + R"(
[[at]]
t_s = 1.0
fault = "force_plate.left"
mode = "noise"

[[at]]
t_s = 1.0
fault = "walker"
mode = "drop"
rate = 2.0

[[at]]
t_s = 1.0
fault = "control_loop"
mode = "stall"

[[at]]
t_s = 1.0
fault = "actuator"
mode = "fault"
direction = "FO"

[[at]]
t_s = 1.0
fault = "force_plate.left.fz"
mode = "off"

[[at]]
t_s = 1.0
fault = "stimulator"
mode = "channel_failure"

[[at]]
t_s = 50.0
fault = "walker"
mode = "off"
duration_s = -1

[[at]]
t_s = 1.0
fault = "actuator"
mode = "stuck_pulling"
magnitude = 30.0
direction = "UP"

[[expect]]
always = "no_fault"
)");
  EXPECT_NE(find(ps, "at[1].magnitude"), nullptr);
  EXPECT_NE(find(ps, "at[2].rate"), nullptr);
  EXPECT_NE(find(ps, "at[3].duration_s"), nullptr);
  EXPECT_NE(find(ps, "at[4].direction"), nullptr);
  EXPECT_NE(find(ps, "at[5].fault"), nullptr);
  EXPECT_NE(find(ps, "at[6].fault"), nullptr);
  EXPECT_NE(find(ps, "at[7].t_s"), nullptr);
  EXPECT_NE(find(ps, "at[7].duration_s"), nullptr);
  EXPECT_NE(find(ps, "at[8].direction"), nullptr);
}

TEST_F(ScenarioFile, StructuralMistakesAreNamed) {
  auto ps = problems("[scenario]\nsubject = \"S1\"\nseed = 1\nduration_s = 5\n");
  EXPECT_NE(find(ps, "expect"), nullptr);  // at least one expectation

  ps = problems(kHeader + "[[expect]]\nwithin_s = [1.0, 2.0]\nalways = \"no_fault\"\n");
  EXPECT_NE(find(ps, "expect[1].always"), nullptr);

  ps = problems(kHeader + "[[expect]]\nwithin_s = [1.0, 2.0]\n");
  EXPECT_NE(find(ps, "expect[1].state"), nullptr);  // nothing to expect

  ps = problems(kHeader + "[[expect]]\nalways = \"no_fault\"\nstate = \"sit\"\n");
  EXPECT_NE(find(ps, "expect[1].state"), nullptr);

  ps = problems(kHeader + "[[at]]\nt_s = 1.0\ncommand = \"stand\"\nfault = \"walker\"\nmode = \"off\"\n"
                "[[expect]]\nalways = \"no_fault\"\n");
  EXPECT_NE(find(ps, "at[1].command"), nullptr);

  ps = problems(kHeader + "[[expect]]\nwithin_s = [1.0, 99.0]\nstate = \"sit\"\n");
  EXPECT_NE(find(ps, "expect[1].within_s"), nullptr);

  ps = problems(kHeader + "extra = 1\n[[expect]]\nalways = \"no_fault\"\n");
  EXPECT_NE(find(ps, "scenario.extra"), nullptr);  // TOML puts it in [scenario]

  ps = problems("at = 3\n[scenario]\nsubject = \"S1\"\nseed = 1\nduration_s = 5\n"
                "[[expect]]\nalways = \"no_fault\"\n");
  EXPECT_NE(find(ps, "at"), nullptr);

  ps = problems("this is not toml");
  ASSERT_EQ(ps.size(), 1u);
  EXPECT_NE(ps[0].rule.find("not valid TOML"), std::string::npos);

  EXPECT_THROW(load_scenario(dir_ / "missing.toml"), config::ConfigError);
}

TEST_F(ScenarioFile, ProfileDependentKeysAreCheckedAgainstTheProfile) {
  const fs::path p = write(kHeader + R"(
[[at]]
t_s = 1.0
fault = "stimulator.channel.99"
mode = "channel_failure"

[[at]]
t_s = 2.0
command = "lean sideways"

[[expect]]
always = "no_fault"
)");
  const Scenario s = load_scenario(p);
  try {
    load_scenario_profile(s);
    FAIL() << "accepted";
  } catch (const config::ConfigError& e) {
    ASSERT_EQ(e.problems().size(), 2u);
    EXPECT_EQ(e.problems()[0].key, "at[1].fault");
    EXPECT_NE(e.problems()[0].rule.find("no stimulator channel 99"), std::string::npos);
    EXPECT_EQ(e.problems()[1].key, "at[2].command");
    EXPECT_NE(e.problems()[1].rule.find("forward-right"), std::string::npos);
  }
  const fs::path unknown = write(
      "[scenario]\nsubject = \"S9\"\nseed = 1\nduration_s = 5\n[[expect]]\nalways = \"no_fault\"\n",
      "u.toml");
  EXPECT_THROW(load_scenario_profile(load_scenario(unknown)), config::ConfigError);
}

TEST_F(ScenarioFile, EveryFlagNameIsAcceptedAsAnExpectation) {
  for (std::size_t i = 0; i < safety::kFlagCount; ++i) {
    const std::string name(safety::to_string(static_cast<safety::FlagId>(i)));
    const fs::path p = write(kHeader + "[[expect]]\nwithin_s = [1.0, 2.0]\nflag = \"" + name + "\"\n");
    const Scenario s = load_scenario(p);
    ASSERT_TRUE(s.expectations[0].flag) << name;
    EXPECT_EQ(safety::to_string(*s.expectations[0].flag), name);
  }
  EXPECT_FALSE(problems(kHeader + "[[expect]]\nwithin_s = [1.0, 2.0]\nflag = \"plate_on_fire\"\n")
                   .empty());
}

// [scenario] model (issue 13, "Selection"): which simulated subject the scenario runs.
TEST_F(ScenarioFile, ModelDefaultsToTwoPlaneAndNamesEitherRung) {
  const std::string body = R"(
[[expect]]
always = "pw_within_limits"
)";
  EXPECT_EQ(load_scenario(write(kHeader + body, "default.toml")).model, sim::SubjectModel::two_plane);
  EXPECT_EQ(load_scenario(write(kHeader + "model = \"two-plane\"\n" + body, "two.toml")).model,
            sim::SubjectModel::two_plane);
  EXPECT_EQ(load_scenario(write(kHeader + "model = \"3d\"\n" + body, "3d.toml")).model,
            sim::SubjectModel::three_d);
}

TEST_F(ScenarioFile, ABadModelIsRefusedNamingFileKeyValueAndTheAllowedValues) {
  const std::string body = R"(
[[expect]]
always = "pw_within_limits"
)";
  for (const auto& [value, rule_part] :
       {std::pair<std::string, std::string>{"\"3-d\"", "must be one of: two-plane"},
        {"\"Two-Plane\"", "must be one of: two-plane"},
        {"3", "must be a string"}}) {
    const auto ps = problems(kHeader + "model = " + value + "\n" + body);
    const config::ConfigProblem* p = find(ps, "scenario.model");
    ASSERT_NE(p, nullptr) << value;
    EXPECT_EQ(p->value, value);
    EXPECT_NE(p->rule.find(rule_part), std::string::npos) << p->rule;
    if (value != "3") {
      EXPECT_NE(p->rule.find("3d (rung 2"), std::string::npos) << p->rule;
    }
  }
}

// subject_fault (issue 13): the text an engine fault's message must contain; only a 3-D
// scenario can expect one, and an empty text is no expectation.
TEST_F(ScenarioFile, SubjectFaultIsTextTheEngineMessageContainsOnTheThreeDSubjectOnly) {
  const std::string three_d = kHeader + "model = \"3d\"\n";
  const std::string expect = "\n[[expect]]\nwithin_s = [1.0, 2.0]\nsubject_fault = ";
  const Scenario s = load_scenario(write(three_d + expect + "\"MuJoCo\"\n", "ok.toml"));
  ASSERT_EQ(s.expectations.size(), 1u);
  EXPECT_EQ(s.expectations[0].subject_fault, "MuJoCo");
  EXPECT_EQ(s.expectations[0].describe(), "within [1, 2] s: subject fault \"MuJoCo\"");

  const auto empty = problems(three_d + expect + "\"\"\n");
  const config::ConfigProblem* p = find(empty, "expect[1].subject_fault");
  ASSERT_NE(p, nullptr);
  EXPECT_NE(p->rule.find("text the engine's message contains"), std::string::npos) << p->rule;

  const auto two_plane = problems(kHeader + expect + "\"MuJoCo\"\n");
  p = find(two_plane, "expect[1].subject_fault");
  ASSERT_NE(p, nullptr);
  EXPECT_EQ(p->value, "\"MuJoCo\"");
  EXPECT_NE(p->rule.find("model = \"3d\""), std::string::npos) << p->rule;

  const auto with_always = problems(three_d + "\n[[expect]]\nalways = \"no_fault\"\nsubject_fault = \"x\"\n");
  EXPECT_NE(find(with_always, "expect[1].subject_fault"), nullptr);
}

}  // namespace
}  // namespace stance::app
