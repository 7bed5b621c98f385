// `stance-design calibrate-baseline` as a user runs it: a written profile that loads with the
// scale and its provenance, and refusals that write nothing.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "config/load.hpp"
#include "tests/support/run_command.hpp"

namespace fs = std::filesystem;

namespace {

using stance::test::run_command;

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("stance-calibrate-" + name);
  fs::remove_all(d);
  fs::create_directories(d / "subjects");
  return d;
}

// S2 as it was before its calibration: the shipped file without its strength_scale lines and
// [provenance], in a config tree of its own (limits and model bounds beside it).
fs::path uncalibrated_s2(const fs::path& dir) {
  std::ifstream in(STANCE_SOURCE_DIR "/config/subjects/S2.toml");
  std::stringstream ss;
  ss << in.rdbuf();
  std::string text = ss.str();
  text = std::regex_replace(text, std::regex("strength_scale = 0.7[^\n]*\n"), "");
  text = text.substr(0, text.find("\n[provenance]"));
  const fs::path p = dir / "subjects" / "S2.toml";
  std::ofstream(p) << text << "\n";
  fs::copy_file(STANCE_SOURCE_DIR "/config/limits.toml", dir / "limits.toml");
  fs::copy_file(STANCE_SOURCE_DIR "/config/model_bounds.toml", dir / "model_bounds.toml");
  return p;
}

TEST(CalibrateCommand, WritesTheCalibratedProfileWithItsProvenance) {
  const fs::path dir = fresh_dir("writes");
  const fs::path subject = uncalibrated_s2(dir);
  const fs::path out = dir / "S2_calibrated.toml";
  const auto [code, text] =
      run_command(std::string(STANCE_DESIGN_EXE) + " calibrate-baseline --quiet --subject " +
            subject.string() + " --postures forward --groups ta,gs --step 0.1 --seeds 101 --out " +
            out.string());
  ASSERT_EQ(code, 0) << text;
  EXPECT_NE(text.find("forward (seed 101): fell"), std::string::npos) << text;
  // Forward alone, one seed: 0.9 still falls, 0.8 stands (the whole of S2.toml's calibration,
  // every posture and two seeds, needed 0.7).
  EXPECT_NE(text.find("After (gs x 0.8):"), std::string::npos) << text;
  const stance::config::Profile p = stance::config::load_profile_by_name(out.string());
  for (const stance::config::Muscle& m : p.muscles) {
    const bool gs = m.name == "r_gs" || m.name == "l_gs";
    EXPECT_EQ(m.strength_scale, gs ? 0.8 : 1.0) << m.name;
  }
  ASSERT_TRUE(p.provenance.has_value());
  std::string groups, command, model;
  for (const auto& [k, v] : p.provenance->entries) {
    if (k == "calibrated_groups") groups = v;
    if (k == "command_line") command = v;
    if (k == "model") model = v;
  }
  EXPECT_NE(groups.find("gs"), std::string::npos);
  EXPECT_EQ(model, "\"two-plane\"");  // the simulated subject it was calibrated on (--model)
  EXPECT_NE(command.find("calibrate-baseline"), std::string::npos);
}

TEST(CalibrateCommand, BadInputIsRefusedWithExitTwoAndNothingWritten) {
  const fs::path dir = fresh_dir("refuses");
  const fs::path subject = uncalibrated_s2(dir);
  const fs::path out = dir / "out.toml";
  const std::string base = std::string(STANCE_DESIGN_EXE) + " calibrate-baseline --quiet --subject ";
  struct Case {
    std::string args, says;
  } cases[] = {
      {subject.string() + " --groups xx", "no muscle of S2 is in group 'xx'"},
      {subject.string() + " --postures sideways", "'sideways' is not a posture of S2"},
      {subject.string() + " --step 0", "--step must be in (0, 0.5]"},
      {subject.string() + " --model 3-d",
       "--model: '3-d' is not a simulated subject model; allowed: two-plane (rung 1, default, "
       "fast) or 3d (rung 2: MuJoCo musculoskeletal model)"},
      {(dir / "missing.toml").string(), "missing.toml"},
  };
  for (const Case& c : cases) {
    const auto [code, text] = run_command(base + c.args + " --out " + out.string());
    EXPECT_EQ(code, 2) << c.args << "\n" << text;
    EXPECT_NE(text.find(c.says), std::string::npos) << c.args << "\n" << text;
    EXPECT_FALSE(fs::exists(out)) << c.args;
  }
}

}  // namespace
