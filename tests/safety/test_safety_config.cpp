// config/safety.toml: the shipped file states the defaults; every bad value is rejected with
// file, key, value and rule (config::ConfigError, as the profile loader reports).
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>

#include "safety/safety_config_load.hpp"

namespace stance::safety {
namespace {

const std::string kShipped = std::string(STANCE_SOURCE_DIR) + "/config/safety.toml";

void expect_same(const SafetyConfig& a, const SafetyConfig& b) {
  EXPECT_EQ(a.action, b.action);
  for (const SafetyConfigField& f : safety_config_fields()) {
    EXPECT_DOUBLE_EQ(f.get(a), f.get(b)) << f.key;
  }
}

std::vector<config::ConfigProblem> problems_of(const std::string& text) {
  try {
    parse_safety_config(text, "test.toml");
  } catch (const config::ConfigError& e) {
    return e.problems();
  }
  return {};
}

TEST(SafetyConfig, DefaultsAreValid) { EXPECT_TRUE(validate(default_safety_config()).empty()); }

TEST(SafetyConfig, TheShippedFileIsTheDefaults) {
  const SafetyConfig c = load_safety_config(kShipped);
  expect_same(c, default_safety_config());
  EXPECT_EQ(c.source_file, kShipped);
}

TEST(SafetyConfig, EveryFlagHasAnActionLineInTheShippedFile) {
  // A flag added to FlagId must be documented in config/safety.toml with its action.
  std::ifstream in(kShipped);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (std::size_t i = 0; i < kFlagCount; ++i) {
    const FlagId id = flag_at(i);
    std::string line = "\n";  // appended, not "\n" + ...: GCC 12's -Wrestrict false positive
    line += to_string(id);
    line += " = \"";
    line += to_string(default_action(id));
    line += "\"";
    EXPECT_NE(text.find(line), std::string::npos) << line.substr(1);
  }
}

TEST(SafetyConfig, AnEmptyFileIsTheDefaults) {
  expect_same(parse_safety_config("", "empty.toml"), default_safety_config());
}

TEST(SafetyConfig, ValuesAreApplied) {
  const SafetyConfig c = parse_safety_config(R"(
[actions]
joint_sensors_stale = "warn"
cop_outside_bos = "controlled_sit"
[sensors.force_plates]
stale_timeout_s = 0.05
frozen_samples = 0
[loop]
watchdog_margin_s = 0.2
)", "site.toml");
  EXPECT_EQ(c.of(FlagId::joint_sensors_stale), FaultAction::warn);
  EXPECT_EQ(c.of(FlagId::cop_outside_bos), FaultAction::controlled_sit);
  EXPECT_EQ(c.plates.stale_timeout, from_ms(50));
  EXPECT_EQ(c.plates.frozen_samples, 0);
  EXPECT_EQ(c.watchdog_margin, from_ms(200));
  EXPECT_EQ(c.walker.stale_timeout, from_ms(100)) << "untouched keys keep their defaults";
}

const config::ConfigProblem* find(const std::vector<config::ConfigProblem>& p, const std::string& key) {
  for (const auto& q : p) {
    if (q.key == key) return &q;
  }
  return nullptr;
}

TEST(SafetyConfig, ProblemsNameFileKeyValueAndRuleAllInOnePass) {
  const auto p = problems_of(R"(
[actions]
estop_input = "warn"
walker_stale = "none"
no_such_flag = "warn"
[sensors.walker]
stale_timeout_s = 2.0
frozen_samples = 3.5
colour = "red"
[pre_stand]
plate_min_bw = 0.4
[mystery]
x = 1
)");
  EXPECT_EQ(p.size(), 8u);
  const auto message = [&](const std::string& key) {
    const config::ConfigProblem* q = find(p, key);
    return q ? q->message() : "(no problem for " + key + ")";
  };
  EXPECT_EQ(message("actions.estop_input"),
            "test.toml: actions.estop_input = \"warn\": is fixed at \"stim_off\" (design.md: e-stop, "
            "stimulator output faults and a broken invariant switch stimulation off)");
  EXPECT_EQ(message("actions.walker_stale"),
            "test.toml: actions.walker_stale = \"none\": must be one of \"warn\", \"hold_baseline\", "
            "\"controlled_sit\", \"stim_off\"");
  EXPECT_EQ(message("actions.no_such_flag"),
            "test.toml: actions.no_such_flag = \"warn\": unknown flag (see safety/flags.hpp for the names)");
  EXPECT_EQ(message("sensors.walker.stale_timeout_s"),
            "test.toml: sensors.walker.stale_timeout_s = 2: must be in [0.005, 0.5] s");
  EXPECT_EQ(message("sensors.walker.frozen_samples"),
            "test.toml: sensors.walker.frozen_samples = 3.5: must be an integer (a count, not a measurement)");
  EXPECT_EQ(message("sensors.walker.colour"), "test.toml: sensors.walker.colour = \"red\": unknown key");
  EXPECT_EQ(message("mystery").rfind("test.toml: mystery = (table): unknown table (known: actions", 0), 0u)
      << message("mystery");
  EXPECT_EQ(message("pre_stand.plate_min_bw"),
            "test.toml: pre_stand.plate_min_bw = 0.4: must be below pre_stand.plate_max_bw = 0.3");
}

TEST(SafetyConfig, CrossFieldRule) {
  const auto p = problems_of("[pre_stand]\nplate_min_bw = 0.2\nplate_max_bw = 0.1\n");
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].message(),
            "test.toml: pre_stand.plate_min_bw = 0.2: must be below pre_stand.plate_max_bw = 0.1");
}

TEST(SafetyConfig, MissingFileAndSyntaxErrors) {
  EXPECT_THROW(load_safety_config("/nonexistent/safety.toml"), config::ConfigError);
  const auto p = problems_of("[actions\n");
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].rule.rfind("not valid TOML", 0), 0u) << p[0].rule;
  // From a file: the problem names the file and the line.
  const std::filesystem::path bad = std::filesystem::temp_directory_path() / "stance_bad_safety.toml";
  std::ofstream(bad) << "[flags]\n[actions\n";
  try {
    load_safety_config(bad);
    ADD_FAILURE() << "a syntax error must be refused";
  } catch (const config::ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(bad.string()), std::string::npos) << what;
    EXPECT_NE(what.find("not valid TOML"), std::string::npos) << what;
    EXPECT_NE(what.find("line 2"), std::string::npos) << what;
  }
  std::filesystem::remove(bad);
}

TEST(SafetyConfig, ValidateRejectsACodeBuiltConfigBelowTheMinimum) {
  SafetyConfig c = default_safety_config();
  c.action[static_cast<std::size_t>(FlagId::invariant_violated)] = FaultAction::hold_baseline;
  c.stimulator_stale_timeout = from_seconds(5.0);
  const auto p = validate(c);
  ASSERT_EQ(p.size(), 2u);
  EXPECT_EQ(p[0], "sensors.stimulator.stale_timeout_s = 5: must be in [0.005, 0.5] s");
  EXPECT_EQ(p[1], "actions.invariant_violated = hold_baseline: must be at least stim_off");
}

}  // namespace
}  // namespace stance::safety
