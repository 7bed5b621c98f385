#pragma once
// Shared by the config tests: a throw-away config directory (limits.toml + subjects/), a small
// valid profile to break one key at a time, and a matcher for "the error names this key".
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <unistd.h>

#include "config/load.hpp"

namespace stance::config::testing {

namespace fs = std::filesystem;

// The site limits the error tests are written against (the shipped values, fixed here so a
// change to config/limits.toml cannot silently change what these tests check).
inline const std::string kTestLimits = R"(hardware_pw_max_us = 250
pulse_frequency_hz = 20.0
slew_limit_us_per_s = 5000.0
standing_time_limit_s = 1800.0
[electrode.intramuscular]
amplitude_max_ma = 20.0
charge_max_uc = 5.0
[electrode.epimysial]
amplitude_max_ma = 20.0
charge_max_uc = 5.0
[electrode.nerve_cuff]
amplitude_max_ma = 2.0
charge_max_uc = 0.5
[electrode.surface]
amplitude_max_ma = 100.0
charge_max_uc = 25.0
)";

// Valid against kTestLimits. Each value a test breaks is written so it occurs once.
inline const std::string kValidProfile = R"([subject]
name = "T1"
mass_kg = 70.0
height_m = 1.75
[control]
rate_hz = 100
[gains.ap]
kp = 15.0e-3
kd = 1.2e-3
ki = 1.2e-3
n = 8
[gains.ml]
kp = 1.1e-3
kd = 1.3e-3
ki = 2.5e-3
n = 10
[pulls]
fo_pct_bw = 3.0
ba_pct_bw = 2.0
ri_pct_bw = 3.5
le_pct_bw = 4.0
[base_of_support]
polygon_mm = [[-60, 150], [200, 150], [200, -150], [-60, -150]]
[[posture]]
name = "erect"
target_x_mm = 20.0
target_y_mm = 0.0
tolerance_mm = 10.0
[[posture]]
name = "forward"
target_x_mm = 70.0
target_y_mm = 0.5
tolerance_mm = 12.0
[[muscle]]
name = "r_gs"
channel = 13
function = "controlled"
plane = "ap"
direction = -1
p_norm_us = 0
p_max_us = 36
lean_p_norm_us = 8
amplitude_ma = 20.0
electrode = "intramuscular"
[[muscle]]
name = "l_gx"
channel = 11
function = "postural"
p_norm_us = 250
p_max_us = 250
amplitude_ma = 19.0
electrode = "intramuscular"
[[muscle]]
name = "l_am"
channel = 1
function = "controlled"
plane = "ml"
direction = 1
p_norm_us = 7
p_max_us = 52
amplitude_ma = 2.0
electrode = "nerve_cuff"
)";

// `text` with the single occurrence of `from` replaced; fails the test if `from` is not there
// exactly once, so a test cannot quietly stop breaking what it means to break.
inline std::string replaced(const std::string& text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "test bug: '" << from << "' not in the profile";
  if (at == std::string::npos) return text;
  EXPECT_EQ(text.find(from, at + 1), std::string::npos) << "test bug: '" << from << "' is not unique";
  std::string out = text;
  out.replace(at, from.size(), to);
  return out;
}

// A config directory under the system temp dir, unique per test and process, removed after.
class TempConfig {
 public:
  explicit TempConfig(const std::string& suffix = "") {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    root_ = fs::temp_directory_path() /
            ("stance_config_" + std::string(info->test_suite_name()) + "_" + info->name() + suffix + "_" +
             std::to_string(::getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_ / "subjects");
  }
  ~TempConfig() {
    std::error_code ec;
    fs::remove_all(root_, ec);
  }
  TempConfig(const TempConfig&) = delete;
  TempConfig& operator=(const TempConfig&) = delete;

  const fs::path& root() const { return root_; }
  fs::path write(const std::string& relative, const std::string& text) const {
    const fs::path p = root_ / relative;
    fs::create_directories(p.parent_path());
    std::ofstream(p) << text;
    return p;
  }

 private:
  fs::path root_;
};

// The shipped config/model_bounds.toml, for test config trees that must carry their own.
inline std::string shipped_model_bounds() {
  std::ifstream in(fs::path(STANCE_SOURCE_DIR) / "config" / "model_bounds.toml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_FALSE(text.empty()) << "test bug: cannot read the shipped model_bounds.toml";
  return text;
}

// Points STANCE_CONFIG_DIR at `dir` for one scope, restoring it even when the test throws.
class ScopedConfigDir {
 public:
  explicit ScopedConfigDir(const fs::path& dir) {
    const char* before = std::getenv("STANCE_CONFIG_DIR");
    had_ = before != nullptr;
    if (had_) saved_ = before;
    ::setenv("STANCE_CONFIG_DIR", dir.c_str(), 1);
  }
  ~ScopedConfigDir() {
    if (had_) ::setenv("STANCE_CONFIG_DIR", saved_.c_str(), 1);
    else ::unsetenv("STANCE_CONFIG_DIR");
  }
  ScopedConfigDir(const ScopedConfigDir&) = delete;
  ScopedConfigDir& operator=(const ScopedConfigDir&) = delete;

 private:
  bool had_ = false;
  std::string saved_;
};

// Loads `profile_text` against kTestLimits and returns the ConfigError's problems (failing the
// test if it loaded).
inline std::vector<ConfigProblem> problems_loading(const std::string& profile_text,
                                                   const std::string& limits_text = kTestLimits) {
  TempConfig dir("_load");
  const fs::path limits_file = dir.write("limits.toml", limits_text);
  const fs::path profile_file = dir.write("subjects/T1.toml", profile_text);
  try {
    const SiteLimits limits = load_limits(limits_file);
    load_profile(profile_file, limits);
  } catch (const ConfigError& e) {
    for (const auto& p : e.problems()) EXPECT_EQ(p.file.empty(), false) << p.message();
    return e.problems();
  }
  ADD_FAILURE() << "the profile loaded, but it should have been rejected";
  return {};
}

inline std::vector<ConfigProblem> problems_loading_limits(const std::string& limits_text) {
  TempConfig dir("_limits");
  try {
    load_limits(dir.write("limits.toml", limits_text));
  } catch (const ConfigError& e) {
    return e.problems();
  }
  ADD_FAILURE() << "the limits file loaded, but it should have been rejected";
  return {};
}

// True when one problem has exactly `key`, a value containing `value` and a rule containing
// `rule`; otherwise lists what was reported.
inline ::testing::AssertionResult HasProblem(const std::vector<ConfigProblem>& problems,
                                             const std::string& key, const std::string& value,
                                             const std::string& rule) {
  for (const auto& p : problems) {
    if (p.key == key && p.value.find(value) != std::string::npos &&
        p.rule.find(rule) != std::string::npos) {
      return ::testing::AssertionSuccess();
    }
  }
  auto failure = ::testing::AssertionFailure();
  failure << "no problem with key '" << key << "', value containing '" << value
          << "' and rule containing '" << rule << "'; reported:";
  for (const auto& p : problems) failure << "\n  " << p.message();
  return failure;
}

}  // namespace stance::config::testing
