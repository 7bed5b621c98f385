// `stance-design delay-margin` as a user runs it: the JSON it writes (keys, inputs, values),
// the table it prints, its --help, and refusals that exit 2, name the option and write nothing.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/support/run_command.hpp"

namespace fs = std::filesystem;

namespace {

using stance::test::run_command;

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("stance-delay-margin-" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string exe() { return std::string(STANCE_DESIGN_EXE) + " delay-margin"; }

nlohmann::json read_json(const fs::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

TEST(DelayMarginCommand, WritesTheThreeNumbersWithTheirInputs) {
  const fs::path out = fresh_dir("writes") / "margins.json";
  const auto [code, text] = run_command(exe() + " --json " + out.string());
  ASSERT_EQ(code, 0) << text;
  EXPECT_NE(text.find("largest stable delay (Nyquist)       0.2982 s"), std::string::npos) << text;
  EXPECT_NE(text.find("phase margin at 135 ms               31.48 deg"), std::string::npos) << text;
  EXPECT_NE(text.find("largest delay with >= 20 deg margin  0.1945 s"), std::string::npos) << text;
  const nlohmann::json j = read_json(out);
  // The seed 002 §II.A / §III.A defaults, recorded.
  EXPECT_EQ(j["inputs"]["kp_n_m_per_rad"], 750.0);
  EXPECT_EQ(j["inputs"]["kd_n_m_s_per_rad"], 350.0);
  EXPECT_EQ(j["inputs"]["mass_kg"], 76.0);
  EXPECT_EQ(j["inputs"]["inertia_kg_m2"], 66.0);
  EXPECT_EQ(j["inputs"]["com_height_m"], 0.87);
  EXPECT_EQ(j["inputs"]["butterworth"], false);
  EXPECT_TRUE(j["inputs"]["butterworth_rate_hz"].is_null());
  // The closed form of the unfiltered loop (test_delay_margin.cpp): 0.29819 s, 31.48 deg, 0.19452
  // s.
  EXPECT_NEAR(j["largest_stable_delay_s"].get<double>(), 0.29819, 1e-4);
  EXPECT_NEAR(j["phase_margin_deg_at_135ms"].get<double>(), 31.483, 1e-2);
  EXPECT_NEAR(j["largest_delay_with_20deg_margin_s"].get<double>(), 0.19452, 1e-4);
  EXPECT_FALSE(fs::exists(out.string() + ".tmp"));
}

TEST(DelayMarginCommand, ButterworthAndOtherGainsAndBodiesAreHonoured) {
  const fs::path dir = fresh_dir("options");
  const fs::path filtered = dir / "filtered.json";
  auto r = run_command(exe() + " --butterworth --rate-hz 1000 --json " + filtered.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  nlohmann::json j = read_json(filtered);
  EXPECT_EQ(j["inputs"]["butterworth"], true);
  EXPECT_EQ(j["inputs"]["butterworth_rate_hz"], 1000.0);
  EXPECT_NEAR(j["largest_stable_delay_s"].get<double>(), 0.2664, 5e-4);
  EXPECT_LT(j["largest_stable_delay_s"].get<double>(), 0.2982);

  // A heavier, taller body needs more than seed 002's KP: with KP = 750 < m g h = 890 the
  // loop gain never reaches 1 (the pendulum falls whatever the delay) and is refused;
  // KP = 1200 is analysed.
  const fs::path heavy = dir / "heavy.json";
  r = run_command(exe() + " --mass 100 --com-height 0.907 --inertia 90 --json " + heavy.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("no gain crossover"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("--kp 750 --kd 350 on m 100 kg, I 90 kg m^2, h 0.907 m"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(heavy));
  r = run_command(exe() + " --kp 1200 --kd 400 --mass 100 --com-height 0.907 --inertia 90 --json " +
                  heavy.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  j = read_json(heavy);
  EXPECT_EQ(j["inputs"]["kp_n_m_per_rad"], 1200.0);
  EXPECT_EQ(j["inputs"]["inertia_kg_m2"], 90.0);
  EXPECT_GT(j["largest_stable_delay_s"].get<double>(),
            j["largest_delay_with_20deg_margin_s"].get<double>());
}

TEST(DelayMarginCommand, BadInputIsRefusedWithExitTwoAndNothingWritten) {
  const fs::path dir = fresh_dir("refuses");
  const fs::path out = dir / "margins.json";
  struct Case {
    std::string args, says;
  } cases[] = {
      {"--inertia 0", "--inertia 0: the inertia about the ankle must be > 0"},
      {"--inertia -66", "--inertia -66"},
      {"--mass 0", "--mass 0: must be > 0 kg"},
      {"--com-height -0.87", "--com-height -0.87"},
      {"--kp -750", "--kp -750: the gain must be >= 0"},
      {"--kd -1", "--kd -1: the gain must be >= 0"},
      {"--kp 0 --kd 0", "no gain crossover"},
      {"--kp 600", "unstable at zero delay"},
      {"--rate-hz 1000",
       "--rate-hz is the Butterworth filter's sample rate: it needs --butterworth"},
      {"--butterworth --rate-hz 15", "--rate-hz 15: must be above twice the 10 Hz cutoff"},
      {"--butterworth --rate-hz 1e6", "--rate-hz 1000000: must be at most 10000 Hz"},
      {"--kp nan", "--kp nan"},
  };
  for (const Case& c : cases) {
    const auto [code, text] = run_command(exe() + " " + c.args + " --json " + out.string());
    EXPECT_EQ(code, 2) << c.args << "\n" << text;
    EXPECT_NE(text.find("nothing was written"), std::string::npos) << c.args << "\n" << text;
    EXPECT_NE(text.find(c.says), std::string::npos) << c.args << "\n" << text;
    EXPECT_FALSE(fs::exists(out)) << c.args;
    EXPECT_FALSE(fs::exists(out.string() + ".tmp")) << c.args;
  }
  // A directory that does not exist, and no --json at all.
  auto r = run_command(exe() + " --json " + (dir / "absent" / "m.json").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("does not exist"), std::string::npos) << r.output;
  r = run_command(exe());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--json"), std::string::npos) << r.output;
  // A refusal leaves an earlier result as it was.
  std::ofstream(out) << "earlier\n";
  r = run_command(exe() + " --kp 600 --json " + out.string());
  EXPECT_EQ(r.exit_code, 2);
  std::ifstream in(out);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "earlier");
}

TEST(DelayMarginCommand, HelpNamesEveryOptionAndItsDefault) {
  const auto [code, text] = run_command(exe() + " --help");
  EXPECT_EQ(code, 0) << text;
  for (const char* s :
       {"--kp", "--kd", "--mass", "--inertia", "--com-height", "--butterworth", "--rate-hz",
        "--json", "750", "350", "76", "66", "0.87", "100", "about the ankle", "sample-and-hold"}) {
    EXPECT_NE(text.find(s), std::string::npos) << s << "\n" << text;
  }
}

}  // namespace
