// A --record CSV and its sidecar SESSION.csv.json, written by `stance run` and read back by
// Recording (the input of `stance-design identify`, issue 12 §1-2).
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "app/recorder.hpp"
#include "app/recording_file.hpp"
#include "config/identity_hash.hpp"
#include "config/load.hpp"
#include "tests/support/run_command.hpp"

namespace stance::app {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// A fresh directory per test, removed first so nothing of an earlier run can be read back.
fs::path fresh_dir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path dir = fs::temp_directory_path() /
                       (std::string("stance_recording_") + info->test_suite_name() + "_" + info->name());
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string slurp(const fs::path& f) {
  std::ifstream in(f, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void spit(const fs::path& f, const std::string& text) {
  std::ofstream(f, std::ios::binary) << text;
}

using stance::test::run_command;

RecordingSidecar example_sidecar(const config::Profile& p) {
  RecordingSidecar s;
  s.stance_version = "0.1.0";
  s.seed = 7;
  s.command_line = "stance run --record x.csv";
  s.subject = p.subject.name;
  s.identity_hash = config::identity_hash(p);
  s.drivers = "sim";
  s.model = sim::SubjectModel::two_plane;
  return s;
}

// Every kind of value a tick writes, with the ones that are hard to print and read exactly.
std::vector<TickRecord> tricky_records(const config::Profile& p) {
  std::vector<TickRecord> out;
  TickRecord a;
  a.t = 12'340'000'000;
  a.tick = 1234;
  a.state = states::State::lean_target;
  a.ramp = true;
  a.action = safety::FaultAction::none;
  a.feedback_on = true;
  a.cop_valid = true;
  a.cop_mm = {0.1 + 0.2, -1.0 / 3.0};
  a.target_mm = {45.0, -12.5};
  a.c_ap = -0.123456789012345678;
  a.c_ml = 5e-324;  // the smallest subnormal
  a.clamped = true;
  a.active_flags = "cop_invalid;plate_overload";
  a.fz_left_n = 1.7976931348623157e308;
  a.fz_right_n = -0.0;
  a.walker_n = {1e-17, 12.5, -3.0};
  a.pull_n = 20.19;
  a.pull_dir = PullDirection::ri;
  a.controller = config::ControllerMode::joint;
  a.blending = true;
  a.blend_from = config::ControllerMode::cop;
  a.has_joint_error = true;
  a.joint_error_rad = {0.1 + 0.2, -1e-300, 0.0, -0.0, 1.0 / 3.0, 5e-324, -2.5, 3.0, 1e300};
  for (std::size_t i = 0; i < p.muscles.size(); ++i) a.applied_pw_us.push_back(static_cast<int>(i * 7));
  out.push_back(a);

  TickRecord b;  // no CoP (NaN), no pull, no flags
  b.t = 12'350'000'000;
  b.tick = 1235;
  b.state = states::State::sit;
  b.cop_valid = false;
  b.cop_mm = {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
  b.c_ap = std::numeric_limits<double>::infinity();
  b.c_ml = -std::numeric_limits<double>::infinity();
  b.applied_pw_us.assign(p.muscles.size(), 0);
  out.push_back(b);
  return out;
}

// A recording as the recorder writes it, with its sidecar.
fs::path write_recording(const fs::path& dir, const config::Profile& p,
                         const std::vector<TickRecord>& records) {
  const fs::path csv = dir / "session.csv";
  CsvRecorder rec(csv, p);
  for (const TickRecord& r : records) rec.write(r);
  rec.close();
  write_sidecar(csv, example_sidecar(p));
  return csv;
}

// The message of the RecordingError that loading `csv` throws ("" if none is thrown).
std::string load_error(const fs::path& csv) {
  try {
    Recording::load(csv);
  } catch (const RecordingError& e) {
    return e.what();
  }
  return "";
}

bool same_double(double expected, double actual) {
  if (std::isnan(expected)) return std::isnan(actual);
  return std::memcmp(&expected, &actual, sizeof expected) == 0;  // -0.0 is not 0.0
}

TEST(RecordingFile, RunRecordWritesTheSidecarWithSeedSubjectAndIdentity) {
  const fs::path dir = fresh_dir();
  const fs::path csv = dir / "X.csv";
  const std::string args =
      "run --duration 8 --record " + csv.string() + " --no-telemetry --seed 5 --quiet";
  const auto [code, output] = run_command(std::string(STANCE_EXE) + " " + args);
  ASSERT_EQ(code, 0) << output;

  // The JSON as any tool reads it, not only through read_sidecar.
  ASSERT_TRUE(fs::exists(dir / "X.csv.json"));
  const json doc = json::parse(slurp(dir / "X.csv.json"));
  for (const char* key : {"format", "stance_version", "seed", "command_line", "subject",
                          "identity_hash", "drivers"}) {
    EXPECT_TRUE(doc.contains(key)) << key;
  }
  EXPECT_EQ(doc["format"], 1);
  EXPECT_EQ(doc["stance_version"], STANCE_VERSION);
  EXPECT_EQ(doc["seed"], 5);
  EXPECT_EQ(doc["command_line"], std::string(STANCE_EXE) + " " + args);
  EXPECT_EQ(doc["subject"], "S1");
  EXPECT_EQ(doc["identity_hash"], config::identity_hash(config::load_profile_by_name("S1")));
  EXPECT_EQ(doc["drivers"], "sim");
  EXPECT_EQ(doc["model"], "two-plane");
  EXPECT_FALSE(doc.contains("mjcf"));
  EXPECT_FALSE(fs::exists(dir / "X.csv.json.tmp")) << "the temporary file was renamed";

  const Recording r = Recording::load(csv);
  EXPECT_EQ(r.sidecar().seed, std::optional<std::uint64_t>(5));
  EXPECT_EQ(r.sidecar().subject, "S1");
  EXPECT_EQ(r.columns(), CsvRecorder::columns(config::load_profile_by_name("S1")));
  ASSERT_EQ(r.rows(), 801u);  // 0 .. 8 s at 100 Hz
  EXPECT_EQ(r.numbers("t_s").front(), 0.0);
  EXPECT_EQ(r.numbers("t_s").back(), 8.0);
  EXPECT_EQ(r.numbers("tick").back(), 800.0);
  EXPECT_EQ(r.text("state").front(), "sit");
  EXPECT_EQ(r.numbers("walker_x_n").size(), 801u);

  // The file's SHA-256, as coreutils computes it.
  const auto [sum_code, sum] = run_command("sha256sum " + csv.string());
  ASSERT_EQ(sum_code, 0) << sum;
  EXPECT_EQ(r.sha256(), sum.substr(0, 64));
}

TEST(RecordingFile, ScenarioRecordWritesTheSidecarWithTheScenariosSeed) {
  const fs::path dir = fresh_dir();
  const fs::path csv = dir / "S.csv";
  const std::string args = "scenario --quiet --record " + csv.string() + " " +
                           STANCE_SOURCE_DIR "/config/scenarios/actuator_fault.toml";
  const auto [code, output] = run_command(std::string(STANCE_EXE) + " " + args);
  ASSERT_EQ(code, 0) << output;
  const Recording r = Recording::load(csv);
  EXPECT_EQ(r.sidecar().seed, std::optional<std::uint64_t>(14));  // actuator_fault.toml: seed = 14
  EXPECT_EQ(r.sidecar().command_line, std::string(STANCE_EXE) + " " + args);
  EXPECT_EQ(r.sidecar().identity_hash, config::identity_hash(config::load_profile_by_name("S1")));
  EXPECT_EQ(r.sidecar().drivers, "sim");
  EXPECT_GT(r.rows(), 0u);
}

// A recording whose sidecar cannot be written does not start: no CSV without its sidecar.
TEST(RecordingFile, RunRefusesToRecordWithoutItsSidecar) {
  const fs::path dir = fresh_dir();
  const fs::path csv = dir / "X.csv";
  fs::create_directories(dir / "X.csv.json.tmp");  // where the sidecar's temporary file goes
  const auto [code, output] = run_command(std::string(STANCE_EXE) + " run --duration 2 --record " +
                                    csv.string() + " --no-telemetry --quiet");
  EXPECT_EQ(code, 1) << output;
  EXPECT_NE(output.find("cannot write recording sidecar '" + csv.string() + ".json'"),
            std::string::npos)
      << output;
  EXPECT_FALSE(fs::exists(csv)) << "the CSV was removed";
  EXPECT_FALSE(fs::exists(dir / "X.csv.json"));
  EXPECT_EQ(output.find("transition"), std::string::npos) << "no session ran: " << output;
}

TEST(RecordingFile, EveryColumnReadsBackExactlyNaNIncluded) {
  const fs::path dir = fresh_dir();
  const config::Profile p = config::load_profile_by_name("S1");
  const std::vector<TickRecord> records = tricky_records(p);
  const fs::path csv = write_recording(dir, p, records);
  const Recording r = Recording::load(csv);
  ASSERT_EQ(r.rows(), records.size());
  ASSERT_EQ(r.columns(), CsvRecorder::columns(p));

  for (std::size_t i = 0; i < records.size(); ++i) {
    const TickRecord& t = records[i];
    const std::pair<const char*, double> expected[] = {
        {"t_s", static_cast<double>(t.t) / 1e9}, {"tick", static_cast<double>(t.tick)},
        {"ramp", t.ramp ? 1.0 : 0.0},             {"feedback", t.feedback_on ? 1.0 : 0.0},
        {"cop_valid", t.cop_valid ? 1.0 : 0.0},   {"cop_x_mm", t.cop_mm.x},
        {"cop_y_mm", t.cop_mm.y},                 {"target_x_mm", t.target_mm.x},
        {"target_y_mm", t.target_mm.y},           {"c_ap", t.c_ap},
        {"c_ml", t.c_ml},                         {"clamped", t.clamped ? 1.0 : 0.0},
        {"fz_left_n", t.fz_left_n},               {"fz_right_n", t.fz_right_n},
        {"walker_x_n", t.walker_n.x},             {"walker_y_n", t.walker_n.y},
        {"walker_z_n", t.walker_n.z},             {"pull_n", t.pull_n}};
    for (const auto& [column, value] : expected) {
      EXPECT_TRUE(same_double(value, r.numbers(column)[i]))
          << column << " row " << i << ": wrote " << value << ", read " << r.numbers(column)[i];
    }
    for (std::size_t m = 0; m < p.muscles.size(); ++m) {
      EXPECT_EQ(r.numbers("pw_" + p.muscles[m].name)[i], t.applied_pw_us[m]) << p.muscles[m].name;
    }
    EXPECT_EQ(r.text("state")[i], states::to_string(t.state));
    EXPECT_EQ(r.text("action")[i], safety::to_string(t.action));
    EXPECT_EQ(r.text("pull_dir")[i], t.pull_dir ? to_string(*t.pull_dir) : "");
    EXPECT_EQ(r.text("active_flags")[i], t.active_flags);
    EXPECT_EQ(r.text("controller")[i], i == 0 ? "cop>joint" : "cop");
    const char* joints[] = {"trunk_pitch", "r_ankle_pf", "l_ankle_pf", "r_knee_fe", "l_knee_fe",
                            "r_hip_fe",    "l_hip_fe",   "r_hip_ab",   "l_hip_ab"};
    for (std::size_t j = 0; j < 9; ++j) {
      const double got = r.numbers("joint_err_" + std::string(joints[j]) + "_rad")[i];
      if (t.has_joint_error) EXPECT_TRUE(same_double(t.joint_error_rad[j], got)) << joints[j];
      else EXPECT_TRUE(std::isnan(got)) << joints[j] << ": no reference is an empty cell, NaN";
    }
  }
  EXPECT_EQ(r.text("state")[0], "lean-target");
  EXPECT_TRUE(std::isnan(r.numbers("cop_x_mm")[1]));
  EXPECT_TRUE(std::signbit(r.numbers("fz_right_n")[0])) << "-0 stays -0";

  // And the same values as the recorder's own formatting of each cell gives.
  const std::string row = format_record_row(records[0]);
  std::vector<std::string> cells;
  std::stringstream ss(row);
  for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
  if (row.back() == ',') cells.emplace_back();
  ASSERT_EQ(cells.size(), r.columns().size());
  for (std::size_t c = 0; c < cells.size(); ++c) {
    const std::string& name = r.columns()[c];
    if (name == "state" || name == "action" || name == "pull_dir" || name == "active_flags" ||
        name == "controller") {
      EXPECT_EQ(r.text(name)[0], cells[c]) << name;
    } else {
      EXPECT_TRUE(same_double(std::strtod(cells[c].c_str(), nullptr), r.numbers(name)[0])) << name;
    }
  }
}

TEST(RecordingFile, EmptyNumberCellIsNaNAndTheShaIsOfTheBytes) {
  const fs::path dir = fresh_dir();
  const fs::path csv = dir / "hand.csv";
  // Its SHA-256 computed outside stance: printf 't_s,pull_n,pull_dir\n0,,\n0.01,2.5,RI\n' | sha256sum
  spit(csv, "t_s,pull_n,pull_dir\n0,,\n0.01,2.5,RI\n");
  write_sidecar(csv, example_sidecar(config::load_profile_by_name("S1")));
  const Recording r = Recording::load(csv);
  EXPECT_EQ(r.sha256(), "4f901d6c5b0703a540966570490bae6eaa3e2045aa84579f1e1aa32a7d1001a7");
  ASSERT_EQ(r.rows(), 2u);
  EXPECT_TRUE(std::isnan(r.numbers("pull_n")[0]));
  EXPECT_EQ(r.numbers("pull_n")[1], 2.5);
  EXPECT_EQ(r.text("pull_dir")[0], "");
  EXPECT_EQ(r.text("pull_dir")[1], "RI");
  EXPECT_TRUE(r.has("pull_n"));
  EXPECT_FALSE(r.has("walker_x_n"));
}

TEST(RecordingFile, AskingForAnAbsentOrWrongKindOfColumnNamesIt) {
  const fs::path dir = fresh_dir();
  const config::Profile p = config::load_profile_by_name("S1");
  const fs::path csv = write_recording(dir, p, tricky_records(p));
  const Recording r = Recording::load(csv);
  try {
    r.numbers("walker_w_n");
    FAIL() << "expected an error";
  } catch (const RecordingError& e) {
    EXPECT_EQ(std::string(e.what()), csv.string() + ": no walker_w_n column");
  }
  EXPECT_THROW(r.numbers("state"), RecordingError);
  EXPECT_THROW(r.text("cop_x_mm"), RecordingError);
}

TEST(RecordingFile, TruncatedLastRowIsRefusedNamingItsLine) {
  const fs::path dir = fresh_dir();
  const config::Profile p = config::load_profile_by_name("S1");
  const fs::path csv = write_recording(dir, p, tricky_records(p));
  std::string text = slurp(csv);
  // The session stopped while the last row was being written: three cells and the line break
  // are missing.
  text.pop_back();
  for (int i = 0; i < 3; ++i) text.erase(text.rfind(','));
  spit(csv, text);
  const std::size_t n = CsvRecorder::columns(p).size();
  const std::string err = load_error(csv);
  EXPECT_NE(err.find(csv.string() + ":3: expected " + std::to_string(n) + " cells, found " +
                     std::to_string(n - 3)),
            std::string::npos)
      << err;

  // Cut inside its last number: the count of cells is right, the number may not be.
  text = slurp(csv);
  spit(csv, slurp(csv).substr(0, text.find('\n')) + "\n" + format_record_row(tricky_records(p)[0]));
  const std::string cut = load_error(csv);
  EXPECT_NE(cut.find(csv.string() + ":2: the last row has no line break"), std::string::npos) << cut;
}

TEST(RecordingFile, RowWithAnExtraCellIsRefusedNamingItsLine) {
  const fs::path dir = fresh_dir();
  const config::Profile p = config::load_profile_by_name("S1");
  const fs::path csv = write_recording(dir, p, tricky_records(p));
  std::string text = slurp(csv);
  const std::size_t second_row_end = text.find('\n', text.find('\n') + 1);
  text.insert(second_row_end, ",0");
  spit(csv, text);
  const std::size_t n = CsvRecorder::columns(p).size();
  const std::string err = load_error(csv);
  EXPECT_NE(err.find(csv.string() + ":2: expected " + std::to_string(n) + " cells, found " +
                     std::to_string(n + 1)),
            std::string::npos)
      << err;

  // And one cell short, not at the end of the file.
  // Drop the inserted cell and the one before it: ",147,0" of "...,140,147,0\n".
  const std::size_t previous_comma = text.rfind(',', second_row_end - 1);
  text.erase(previous_comma, second_row_end + 2 - previous_comma);
  spit(csv, text);
  const std::string short_row = load_error(csv);
  EXPECT_NE(short_row.find(csv.string() + ":2: expected " + std::to_string(n) + " cells, found " +
                           std::to_string(n - 1)),
            std::string::npos)
      << short_row;
}

TEST(RecordingFile, LetterInANumberColumnNamesLineAndColumn) {
  const fs::path dir = fresh_dir();
  const fs::path csv = dir / "bad.csv";
  spit(csv, "t_s,cop_x_mm,state\n0,1.5,sit\n0.01,1.2x,sit\n");
  write_sidecar(csv, example_sidecar(config::load_profile_by_name("S1")));
  EXPECT_EQ(load_error(csv), csv.string() + ":3: column cop_x_mm (2): \"1.2x\" is not a number");

  // Only the recorder's text columns may hold words.
  spit(csv, "t_s,mode\n0,fast\n");
  EXPECT_EQ(load_error(csv), csv.string() + ":2: column mode (2): \"fast\" is not a number");
  // A number the recorder never writes that way (leading space, '+') is refused too.
  spit(csv, "t_s\n 1\n");
  EXPECT_NE(load_error(csv).find(":2: column t_s (1)"), std::string::npos);
}

TEST(RecordingFile, EmptyFileHeaderOnlyAndBadHeaderAreRefused) {
  const fs::path dir = fresh_dir();
  const fs::path csv = dir / "x.csv";
  write_sidecar(csv, example_sidecar(config::load_profile_by_name("S1")));
  spit(csv, "");
  EXPECT_EQ(load_error(csv), csv.string() + ": empty file (no header line, no rows)");
  spit(csv, "t_s,cop_x_mm\n");
  EXPECT_EQ(load_error(csv), csv.string() + ": header only, no rows");
  spit(csv, "t_s,t_s\n0,0\n");
  EXPECT_NE(load_error(csv).find(csv.string() + ":1: column t_s appears twice"), std::string::npos);
  spit(csv, "t_s,,x\n0,0,0\n");
  EXPECT_EQ(load_error(csv), csv.string() + ":1: column 2 has no name");
  EXPECT_NE(load_error(dir / "absent.csv").find(dir.string() + "/absent.csv: cannot open"),
            std::string::npos);
}

TEST(RecordingFile, MissingSidecarIsRefused) {
  const fs::path dir = fresh_dir();
  const config::Profile p = config::load_profile_by_name("S1");
  const fs::path csv = write_recording(dir, p, tricky_records(p));
  fs::remove(sidecar_path(csv));
  const std::string err = load_error(csv);
  EXPECT_NE(err.find(csv.string() + ": no sidecar " + csv.string() + ".json"), std::string::npos)
      << err;
}

TEST(RecordingFile, SidecarMissingAKeyIsRefusedNamingFileAndKey) {
  const fs::path dir = fresh_dir();
  const config::Profile p = config::load_profile_by_name("S1");
  const fs::path csv = write_recording(dir, p, tricky_records(p));
  const json good = json::parse(slurp(sidecar_path(csv)));
  for (const char* key : {"format", "stance_version", "seed", "command_line", "subject",
                          "identity_hash", "drivers"}) {
    json doc = good;
    doc.erase(key);
    spit(sidecar_path(csv), doc.dump());
    EXPECT_EQ(load_error(csv), sidecar_path(csv).string() + ": no \"" + key + "\" key");
  }
}

TEST(RecordingFile, SidecarOfAnotherFormatOrBadValuesIsRefused) {
  const fs::path dir = fresh_dir();
  const config::Profile p = config::load_profile_by_name("S1");
  const fs::path csv = write_recording(dir, p, tricky_records(p));
  const fs::path side = sidecar_path(csv);
  const json good = json::parse(slurp(side));
  const auto refusal_with = [&](const char* key, const json& value) {
    json doc = good;
    doc[key] = value;
    spit(side, doc.dump());
    return load_error(csv);
  };
  EXPECT_EQ(refusal_with("format", 2),
            side.string() + ": \"format\" is 2; this stance reads format 1 only");
  EXPECT_NE(refusal_with("seed", -3).find("\"seed\""), std::string::npos);
  EXPECT_NE(refusal_with("seed", "5").find("\"seed\""), std::string::npos);
  EXPECT_NE(refusal_with("identity_hash", "abc").find("\"identity_hash\""), std::string::npos);
  EXPECT_NE(refusal_with("drivers", "usb").find("\"drivers\""), std::string::npos);
  EXPECT_NE(refusal_with("subject", 1).find("\"subject\" must be a string"), std::string::npos);
  spit(side, "{\"format\": 1,");
  EXPECT_NE(load_error(csv).find(side.string() + ": not valid JSON"), std::string::npos);
}

TEST(RecordingFile, SidecarRoundTripsAndHardwareHasNoSeed) {
  const fs::path dir = fresh_dir();
  const fs::path csv = dir / "hw.csv";
  RecordingSidecar s = example_sidecar(config::load_profile_by_name("S1"));
  s.seed.reset();
  s.drivers = "can";
  s.model.reset();  // no simulated subject
  s.command_line = "stance run --drivers can --record \"odd name\".csv";
  write_sidecar(csv, s);
  EXPECT_TRUE(json::parse(slurp(sidecar_path(csv)))["seed"].is_null());
  const RecordingSidecar back = read_sidecar(csv);
  EXPECT_EQ(back.format, 1);
  EXPECT_EQ(back.stance_version, s.stance_version);
  EXPECT_FALSE(back.seed.has_value());
  EXPECT_EQ(back.command_line, s.command_line);
  EXPECT_EQ(back.subject, s.subject);
  EXPECT_EQ(back.identity_hash, s.identity_hash);
  EXPECT_EQ(back.drivers, "can");

  s.seed = 18446744073709551615ULL;  // the whole seed range survives JSON
  write_sidecar(csv, s);
  EXPECT_EQ(read_sidecar(csv).seed, std::optional<std::uint64_t>(18446744073709551615ULL));
}

// "model" (issue 13): which simulated subject ran, and for the 3-D one the engine's model text.
TEST(RecordingFile, SidecarModelRoundTripsWithTheEngineModelFor3d) {
  const fs::path dir = fresh_dir();
  const fs::path csv = dir / "m.csv";
  RecordingSidecar s = example_sidecar(config::load_profile_by_name("S1"));
  s.model = sim::SubjectModel::two_plane;
  write_sidecar(csv, s);
  EXPECT_EQ(json::parse(slurp(sidecar_path(csv)))["model"], "two-plane");
  EXPECT_EQ(read_sidecar(csv).model, sim::SubjectModel::two_plane);
  EXPECT_TRUE(read_sidecar(csv).mjcf.empty());

  s.model = sim::SubjectModel::three_d;
  s.mjcf = "<mujoco model=\"S1\">\n  <option timestep=\"0.001\"/>\n</mujoco>\n";
  write_sidecar(csv, s);
  const json doc = json::parse(slurp(sidecar_path(csv)));
  EXPECT_EQ(doc["model"], "3d");
  EXPECT_EQ(doc["mjcf"], s.mjcf);
  const RecordingSidecar back = read_sidecar(csv);
  EXPECT_EQ(back.model, sim::SubjectModel::three_d);
  EXPECT_EQ(back.mjcf, s.mjcf);

  s.drivers = "can";  // hardware: no simulated subject, "model" is null
  s.seed.reset();
  s.model.reset();
  s.mjcf.clear();
  write_sidecar(csv, s);
  EXPECT_TRUE(json::parse(slurp(sidecar_path(csv)))["model"].is_null());
  EXPECT_FALSE(read_sidecar(csv).model.has_value());

  // Provenance that could not be read back is not written: the file keeps what it had.
  const std::string before = slurp(sidecar_path(csv));
  RecordingSidecar no_mjcf = example_sidecar(config::load_profile_by_name("S1"));
  no_mjcf.model = sim::SubjectModel::three_d;
  EXPECT_THROW(write_sidecar(csv, no_mjcf), std::invalid_argument);
  RecordingSidecar sim_without_model = example_sidecar(config::load_profile_by_name("S1"));
  sim_without_model.model.reset();
  EXPECT_THROW(write_sidecar(csv, sim_without_model), std::invalid_argument);
  EXPECT_EQ(slurp(sidecar_path(csv)), before);
}

// A format-1 sidecar written before "model" existed still loads: a simulated session then
// ran the two-plane subject, a hardware one none.
TEST(RecordingFile, SidecarWithoutModelIsAnOlderRecordingOfTheTwoPlaneSubject) {
  const fs::path dir = fresh_dir();
  const config::Profile p = config::load_profile_by_name("S1");
  const fs::path csv = write_recording(dir, p, tricky_records(p));
  json doc = json::parse(slurp(sidecar_path(csv)));
  doc.erase("model");
  spit(sidecar_path(csv), doc.dump());
  const Recording r = Recording::load(csv);
  EXPECT_EQ(r.sidecar().format, 1);
  EXPECT_EQ(r.sidecar().model, sim::SubjectModel::two_plane);
  doc["drivers"] = "can";
  doc["seed"] = nullptr;
  spit(sidecar_path(csv), doc.dump());
  EXPECT_FALSE(read_sidecar(csv).model.has_value());
}

TEST(RecordingFile, SidecarWithABadOrInconsistentModelIsRefusedNamingTheKey) {
  const fs::path dir = fresh_dir();
  const config::Profile p = config::load_profile_by_name("S1");
  const fs::path csv = write_recording(dir, p, tricky_records(p));
  const fs::path side = sidecar_path(csv);
  const json good = json::parse(slurp(side));
  ASSERT_EQ(good["model"], "two-plane");
  const auto refusal_with = [&](const json& changes) {
    json doc = good;
    for (const auto& [key, value] : changes.items()) doc[key] = value;
    spit(side, doc.dump());
    return load_error(csv);
  };
  EXPECT_EQ(refusal_with({{"model", "3-d"}}),
            side.string() + ": \"model\" must be \"two-plane\", \"3d\" or null (hardware), not \"3-d\"");
  EXPECT_NE(refusal_with({{"model", 2}}).find("\"model\" must be"), std::string::npos);
  EXPECT_EQ(refusal_with({{"model", "3d"}}),
            side.string() + ": no \"mjcf\" key (a model \"3d\" recording keeps the engine's model text)");
  EXPECT_NE(refusal_with({{"model", "3d"}, {"mjcf", ""}}).find("\"mjcf\" must be the MJCF text"),
            std::string::npos);
  EXPECT_NE(refusal_with({{"mjcf", "<mujoco/>"}}).find("\"mjcf\" belongs to a model \"3d\" recording only"),
            std::string::npos);
  EXPECT_NE(refusal_with({{"model", nullptr}}).find("\"model\" is null but \"drivers\" is \"sim\""),
            std::string::npos);
  EXPECT_NE(refusal_with({{"drivers", "can"}}).find("\"drivers\" is \"can\""), std::string::npos);
}

TEST(RecordingFile, UnwritableSidecarIsAnErrorNamingTheFile) {
  const config::Profile p = config::load_profile_by_name("S1");
  try {
    write_sidecar("/nonexistent-dir/x.csv", example_sidecar(p));
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-dir/x.csv.json"), std::string::npos);
  }
}

// A 30-minute session at 100 Hz with S1's 42 columns loads in well under a few seconds.
TEST(RecordingFile, ThirtyMinuteSessionLoadsQuickly) {
  const fs::path dir = fresh_dir();
  const config::Profile p = config::load_profile_by_name("S1");
  const fs::path csv = dir / "long.csv";
  {
    // The recorder's header and rows, written at once (the recorder flushes every row).
    std::string text;
    for (const std::string& c : CsvRecorder::columns(p)) text += c + ",";
    text.back() = '\n';
    TickRecord t = tricky_records(p)[0];
    for (std::uint64_t i = 0; i < 180'000; ++i) {
      t.t = static_cast<Nanos>(i) * 10'000'000;
      t.tick = i;
      t.cop_mm = {std::sin(0.001 * static_cast<double>(i)) * 37.1, 1.0 / (1.0 + static_cast<double>(i))};
      t.walker_n.x = 0.1 * static_cast<double>(i);
      text += format_record_row(t);
      text.push_back('\n');
    }
    spit(csv, text);
  }
  write_sidecar(csv, example_sidecar(p));
  // CPU time, not wall time: the bound is on the work, not on what else the machine runs.
  const auto cpu_seconds = [] {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
  };
  const auto wall_start = std::chrono::steady_clock::now();
  const double cpu_start = cpu_seconds();
  const Recording r = Recording::load(csv);
  const double seconds = cpu_seconds() - cpu_start;
  const double wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  ASSERT_EQ(r.rows(), 180'000u);
  EXPECT_EQ(r.numbers("t_s").back(), 1799.99);
  EXPECT_EQ(r.numbers("walker_x_n").back(), 0.1 * 179'999.0);
  std::printf("loaded %zu rows x %zu columns (%ju bytes): %.3f s CPU, %.3f s wall\n", r.rows(),
              r.columns().size(), static_cast<std::uintmax_t>(fs::file_size(csv)), seconds,
              wall_seconds);
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
  const double bound_s = 20.0;  // instrumented builds run several times slower
#else
  const double bound_s = 2.0;
#endif
  EXPECT_LT(seconds, bound_s);
  fs::remove_all(dir);  // 50 MB: not left in /tmp
}

}  // namespace
}  // namespace stance::app
