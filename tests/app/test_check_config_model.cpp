// `stance check-config FILE --model two-plane|3d` (issue 13, "Bad input": a profile rung 2
// cannot build is refused at load, naming the key). The executable as an operator runs it:
// exit codes and messages. Rung 2's own range (sim/mujoco/segment_parameters.hpp: height
// 1.4-2.1 m, body mass index 15-40) is narrower than the loader's (1.2-2.2 m, 15-45), so the
// profiles below load but cannot build the 3-D subject.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "tests/support/run_command.hpp"

namespace {

namespace fs = std::filesystem;
using Result = stance::test::CommandResult;

Result stance_cmd(const std::string& args) {
  return stance::test::run_command(std::string(STANCE_EXE) + " " + args);
}

// S1 with `key = value` lines of [subject] replaced, written to a directory of this process.
fs::path s1_with(const std::vector<std::pair<std::string, std::string>>& changes,
                 const std::string& name) {
  std::ifstream in(std::string(STANCE_SOURCE_DIR) + "/config/subjects/S1.toml");
  std::stringstream ss;
  ss << in.rdbuf();
  std::string text = ss.str();
  for (const auto& [key, value] : changes) {
    const std::size_t at = text.find("\n" + key + " = ");
    EXPECT_NE(at, std::string::npos) << key;
    if (at == std::string::npos) continue;
    const std::size_t end = text.find('\n', at + 1);
    text.replace(at + 1, end - at - 1, key + " = " + value);
  }
  const fs::path dir = fs::temp_directory_path() / ("stance_check_model_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path file = dir / (name + ".toml");
  std::ofstream(file) << text;
  return file;
}

TEST(CheckConfigModel, A3dSubjectTooTallIsRefusedNamingTheKeyWithExit2) {
  // 2.15 m (the loader takes 1.2-2.2 m) at 90 kg: a body mass index of 19.5, in both ranges.
  const fs::path tall = s1_with({{"height_m", "2.15"}, {"mass_kg", "90.0"}}, "tall");
  const Result r = stance_cmd("check-config " + tall.string() + " --model 3d");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(tall.string() + ": subject.height_m: 2.15 m is outside 1.4-2.1 m"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("REJECTED for --model 3d"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("OK:"), std::string::npos) << r.output;
  // The same file on rung 1, and without a model (the loader's checks only), is valid.
  for (const char* model : {" --model two-plane", ""}) {
    const Result ok = stance_cmd("check-config " + tall.string() + model);
    EXPECT_EQ(ok.exit_code, 0) << model << "\n" << ok.output;
  }
}

TEST(CheckConfigModel, A3dBodyMassIndexAbove40IsRefusedNamingTheMass) {
  const fs::path heavy = s1_with({{"mass_kg", "120.0"}}, "heavy");  // 42.7 kg/m^2 at 1.676 m
  const Result r = stance_cmd("check-config " + heavy.string() + " --model 3d");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("subject.mass_kg: 120 kg"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("outside 15-40"), std::string::npos) << r.output;
  EXPECT_EQ(stance_cmd("check-config " + heavy.string() + " --model two-plane").exit_code, 0);
}

TEST(CheckConfigModel, EveryShippedProfileBuildsBothRungs) {
  for (const char* profile : {"S1", "S2", "seed000"}) {
    for (const char* model : {"two-plane", "3d"}) {
      const Result r = stance_cmd(std::string("check-config ") + profile + " --model " + model);
      EXPECT_EQ(r.exit_code, 0) << profile << " " << model << "\n" << r.output;
      EXPECT_NE(r.output.find(std::string("the ") + model + " simulated subject builds from it"),
                std::string::npos)
          << r.output;
    }
  }
}

TEST(CheckConfigModel, WithoutAModelTheOutputIsTheLoadersAsBefore) {
  const Result r = stance_cmd("check-config S1");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("/S1.toml is valid\n"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("builds from it"), std::string::npos) << r.output;
}

TEST(CheckConfigModel, HelpSaysWhatTheModelChecksAndAnUnknownModelIsAUsageError) {
  const Result help = stance_cmd("check-config --help");
  EXPECT_EQ(help.exit_code, 0);
  for (const char* text : {"--model", "subject.height_m", "subject.mass_kg", "exit 2"}) {
    EXPECT_NE(help.output.find(text), std::string::npos) << text << "\n" << help.output;
  }
  const Result bad = stance_cmd("check-config S1 --model 4d");
  EXPECT_NE(bad.exit_code, 0);
  EXPECT_NE(bad.output.find("'4d' is not a simulated subject model"), std::string::npos)
      << bad.output;
}

}  // namespace
