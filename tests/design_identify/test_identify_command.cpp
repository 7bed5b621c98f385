// `stance-design identify` refuses what it cannot fit, naming what is missing, with exit code
// 2 and nothing written.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "app/recording_file.hpp"
#include "config/identity_hash.hpp"
#include "config/load.hpp"
#include "design/identify/identify_command.hpp"
#include "tests/design_identify/identify_helpers.hpp"

namespace stance::design::identify {
namespace {

namespace fs = std::filesystem;
using testing::s1;

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::path(STANCE_BINARY_DIR) / "identify_command_test";
  fs::create_directories(dir);
  return dir / name;
}

// A recording as `stance run --record` writes it: the CSV and its sidecar.
fs::path write_recording(const std::string& name, const std::string& script, double length_s,
                         const config::Profile& recorded = s1(), bool noise = true) {
  const fs::path csv = scratch(name);
  sim::SimOptions o;
  o.seed = 4;
  o.sensor_noise_scale = noise ? 1.0 : 0.0;
  o.postural_noise_scale = noise ? 1.0 : 0.0;
  const auto run = app::testing::run_script(recorded, app::parse_command_script(script, name), length_s, o,
                                            app::testing::loop_options(app::StimulationMode::feedback));
  app::CsvRecorder rec(csv, s1());
  for (const app::TickRecord& r : run.ticks) rec.write(r);
  rec.close();
  app::RecordingSidecar side;
  side.stance_version = "test";
  side.seed = 4;
  side.command_line = "test";
  side.subject = s1().subject.name;
  side.identity_hash = config::identity_hash(s1());
  side.drivers = "sim";
  side.model = sim::SubjectModel::two_plane;
  app::write_sidecar(csv, side);
  return csv;
}

struct Outcome {
  int code;
  std::string err;
};

Outcome identify_file(const fs::path& csv, const fs::path& out) {
  IdentifyCommandOptions o;
  o.subject = "S1";
  o.record = csv.string();
  o.out = out.string();
  ::testing::internal::CaptureStderr();
  const int code = run_identify_command(o);
  return {code, ::testing::internal::GetCapturedStderr()};
}

void expect_refused(const Outcome& r, const fs::path& out, const std::string& says) {
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find(says), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("nothing written"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
}

const char* kShort = "0.5 stand\n7 pull FO\n";

TEST(IdentifyCommand, RefusesARecordingOfAnotherSubject) {
  const fs::path csv = write_recording("other.csv", kShort, 12.0);
  app::RecordingSidecar side = app::read_sidecar(csv);
  side.subject = "S2";
  side.identity_hash = std::string(64, 'a');
  app::write_sidecar(csv, side);
  const fs::path out = scratch("other_fitted.toml");
  expect_refused(identify_file(csv, out), out, "recording of subject S2 (identity " + std::string(64, 'a') + "), not S1");
}

TEST(IdentifyCommand, RefusesARecordingWithoutWalkerForces) {
  const fs::path csv = write_recording("no_walker.csv", kShort, 12.0);
  // Drop the walker_x_n column from every line.
  std::ifstream in(csv);
  std::stringstream kept;
  std::string line;
  int drop = -1;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) cells.push_back(cell);
    if (line.size() > 0 && line.back() == ',') cells.emplace_back();
    if (drop < 0) drop = static_cast<int>(std::find(cells.begin(), cells.end(), "walker_x_n") - cells.begin());
    cells.erase(cells.begin() + drop);
    for (std::size_t i = 0; i < cells.size(); ++i) kept << (i ? "," : "") << cells[i];
    kept << "\n";
  }
  in.close();
  std::ofstream(csv, std::ios::trunc) << kept.str();
  const fs::path out = scratch("no_walker_fitted.toml");
  expect_refused(identify_file(csv, out), out, "no walker_x_n column");
}

TEST(IdentifyCommand, RefusesARecordingWithoutAPull) {
  const fs::path csv = write_recording("no_pull.csv", "0.5 stand\n", 10.0);
  const fs::path out = scratch("no_pull_fitted.toml");
  expect_refused(identify_file(csv, out), out, "no pull while standing");
}

TEST(IdentifyCommand, RefusesARecordingWithoutQuietStanding) {
  // The first pull 1 s after the settle time, the next before its response is over.
  const fs::path csv = write_recording("no_quiet.csv", "0.5 stand\n5.5 pull FO\n9.5 pull RI\n", 13.0);
  const fs::path out = scratch("no_quiet_fitted.toml");
  expect_refused(identify_file(csv, out), out, "no quiet standing of 2 s");
}

TEST(IdentifyCommand, RefusesARecordingWithoutItsSidecar) {
  const fs::path csv = write_recording("no_sidecar.csv", kShort, 12.0);
  fs::remove(app::sidecar_path(csv));
  const fs::path out = scratch("no_sidecar_fitted.toml");
  expect_refused(identify_file(csv, out), out, "no_sidecar.csv.json");
}

// identify replays on the two-plane subject (rung 1) only: a recording of the 3-D subject
// is refused before any fit, naming the file and the sidecar's model.
TEST(IdentifyCommand, RefusesARecordingOfThe3dSubject) {
  const fs::path csv = write_recording("three_d.csv", kShort, 12.0);
  app::RecordingSidecar side = app::read_sidecar(csv);
  side.model = sim::SubjectModel::three_d;
  side.mjcf = "<mujoco model=\"S1\"/>\n";
  app::write_sidecar(csv, side);
  const fs::path out = scratch("three_d_fitted.toml");
  fs::remove(out);
  expect_refused(identify_file(csv, out), out,
                 csv.string() + ": recorded on the simulated subject model 3d (its sidecar's "
                                "\"model\"); identify replays on the two-plane subject (rung 1) only");
}

TEST(IdentifyCommand, RefusesAnUnknownParameterSet) {
  const fs::path csv = write_recording("bad_fit.csv", kShort, 12.0);
  IdentifyCommandOptions o;
  o.subject = "S1";
  o.record = csv.string();
  o.out = scratch("bad_fit_fitted.toml").string();
  o.fit = "ue,arms";
  ::testing::internal::CaptureStderr();
  const int code = run_identify_command(o);
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_EQ(code, 2);
  EXPECT_NE(err.find("unknown parameter set 'arms'"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(o.out));
}

// The success path, small: one strength fitted to a noise-free recording of S1 with weaker
// GS (test_recovery.cpp does the noisy, many-parameter fits). The
// profile written loads back (what check-config and trial accept) with the fitted value and
// a [provenance] naming the recording by its SHA-256 and identity.
TEST(IdentifyCommand, WritesAFittedProfileWithProvenance) {
  config::Profile weak = s1();
  for (config::Muscle& m : weak.muscles) {
    if (m.name == "r_gs" || m.name == "l_gs") m.strength_scale = 0.8;
  }
  const fs::path csv = write_recording("weak_gs.csv", testing::identification_script(),
                                       testing::kIdentificationLengthS, weak, /*noise=*/false);
  const fs::path out = scratch("weak_gs_fitted.toml");
  fs::remove(out);
  IdentifyCommandOptions o;
  o.subject = "S1";
  o.record = csv.string();
  o.out = out.string();
  o.fit = "strength.gs";
  ::testing::internal::CaptureStdout();
  const int code = run_identify_command(o);
  const std::string printed = ::testing::internal::GetCapturedStdout();
  ASSERT_EQ(code, 0) << printed;
  EXPECT_NE(printed.find("strength_scale.gs"), std::string::npos) << printed;
  const config::Profile fitted = config::load_profile_by_name(out.string());
  ASSERT_NE(fitted.find_muscle("r_gs"), nullptr);
  EXPECT_NEAR(fitted.find_muscle("r_gs")->strength_scale, 0.8, 0.8 * 0.05);
  EXPECT_EQ(fitted.find_muscle("r_gs")->strength_scale, fitted.find_muscle("l_gs")->strength_scale);
  EXPECT_EQ(fitted.find_muscle("r_gm")->strength_scale, 1.0);
  EXPECT_EQ(fitted.upper_extremity, s1().upper_extremity);
  ASSERT_TRUE(fitted.provenance.has_value());
  const auto value = [&](const std::string& key) {
    for (const auto& [k, v] : fitted.provenance->entries) {
      if (k == key) return v;
    }
    return std::string("<absent>");
  };
  const app::Recording rec = app::Recording::load(csv);
  EXPECT_NE(value("recording_sha256").find(rec.sha256()), std::string::npos) << value("recording_sha256");
  EXPECT_NE(value("recording_identity_hash").find(config::identity_hash(s1())), std::string::npos);
  EXPECT_NE(value("fitted").find("strength_scale.gs"), std::string::npos) << value("fitted");
  EXPECT_NE(value("command_line").find("--fit strength.gs"), std::string::npos);
  EXPECT_NE(value("fit_rms_walker_x_n"), "<absent>");
  EXPECT_NE(value("ci95_strength_scale_gs"), "<absent>");
  EXPECT_NE(value("date"), "<absent>");
}

}  // namespace
}  // namespace stance::design::identify
