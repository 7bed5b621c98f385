#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "app/recorder.hpp"
#include "config/load.hpp"

namespace stance::app {
namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) out.push_back(cell);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

TEST(Recorder, HeaderHasTheDocumentedColumnsAndEveryMuscle) {
  const config::Profile p = config::load_profile_by_name("S1");
  const auto cols = CsvRecorder::columns(p);
  for (const char* c : {"t_s", "state", "ramp", "cop_x_mm", "cop_y_mm", "fz_left_n", "fz_right_n",
                        "walker_x_n", "walker_y_n", "walker_z_n", "pull_n", "pull_dir",
                        "target_x_mm", "target_y_mm", "c_ap", "c_ml", "clamped"}) {
    EXPECT_NE(std::find(cols.begin(), cols.end(), c), cols.end()) << c;
  }
  for (const auto& m : p.muscles) {
    EXPECT_NE(std::find(cols.begin(), cols.end(), "pw_" + m.name), cols.end()) << m.name;
  }
  // Issue 14's columns come last, after the muscles, in core/sensors.hpp's Joint order.
  const std::vector<std::string> tail{"controller",
                                      "joint_err_trunk_pitch_rad",
                                      "joint_err_r_ankle_pf_rad",
                                      "joint_err_l_ankle_pf_rad",
                                      "joint_err_r_knee_fe_rad",
                                      "joint_err_l_knee_fe_rad",
                                      "joint_err_r_hip_fe_rad",
                                      "joint_err_l_hip_fe_rad",
                                      "joint_err_r_hip_ab_rad",
                                      "joint_err_l_hip_ab_rad"};
  ASSERT_GE(cols.size(), tail.size());
  EXPECT_EQ(std::vector<std::string>(cols.end() - static_cast<std::ptrdiff_t>(tail.size()), cols.end()), tail);
}

TEST(Recorder, ControllerIsTheModeOrTheBlendAndJointErrorsAreEmptyWithoutAReference) {
  const config::Profile p = config::load_profile_by_name("S1");
  TickRecord r;
  r.applied_pw_us.assign(p.muscles.size(), 0);
  const auto cells = [](const std::string& row) {
    std::vector<std::string> out;
    std::string cell;
    for (char ch : row) {
      if (ch == ',') {
        out.push_back(cell);
        cell.clear();
      } else {
        cell.push_back(ch);
      }
    }
    out.push_back(cell);
    return out;
  };
  const std::size_t controller = CsvRecorder::columns(p).size() - 10;
  auto v = cells(format_record_row(r));
  ASSERT_EQ(v.size(), CsvRecorder::columns(p).size());
  EXPECT_EQ(v[controller], "cop");
  for (std::size_t j = 1; j <= 9; ++j) EXPECT_EQ(v[controller + j], "") << j;

  r.controller = config::ControllerMode::joint;
  r.blending = true;
  r.blend_from = config::ControllerMode::cop;
  r.has_joint_error = true;
  r.joint_error_rad[0] = -0.125;
  r.joint_error_rad[8] = 1.0 / 3.0;
  v = cells(format_record_row(r));
  EXPECT_EQ(v[controller], "cop>joint");
  EXPECT_EQ(v[controller + 1], "-0.125");
  EXPECT_EQ(std::strtod(v[controller + 9].c_str(), nullptr), 1.0 / 3.0);
  EXPECT_EQ(v[controller + 2], "0");

  r.blending = false;
  EXPECT_EQ(cells(format_record_row(r))[controller], "joint");
}

TEST(Recorder, NumbersReadBackExactlyAndFlagsAreZeroOne) {
  const config::Profile p = config::load_profile_by_name("S1");
  TickRecord r;
  r.t = 12'340'000'000;
  r.state = states::State::lean_target;
  r.ramp = true;
  r.cop_valid = true;
  r.cop_mm = {0.1 + 0.2, -1.0 / 3.0};
  r.c_ap = -0.123456789012345678;
  r.walker_n = {1e-17, 12.5, -3.0};
  r.pull_n = 20.19;
  r.pull_dir = PullDirection::ri;
  r.clamped = true;
  r.applied_pw_us.assign(p.muscles.size(), 7);

  const auto path = std::filesystem::temp_directory_path() / "stance_recorder_test.csv";
  {
    CsvRecorder rec(path, p);
    rec.write(r);
    rec.close();
  }
  std::ifstream in(path);
  std::string header, row;
  std::getline(in, header);
  std::getline(in, row);
  const auto h = split(header);
  const auto v = split(row);
  ASSERT_EQ(h.size(), v.size());
  auto col = [&](const std::string& name) {
    return v[static_cast<std::size_t>(std::find(h.begin(), h.end(), name) - h.begin())];
  };
  EXPECT_EQ(col("state"), "lean-target");
  EXPECT_EQ(col("ramp"), "1");
  EXPECT_EQ(col("clamped"), "1");
  EXPECT_EQ(col("pull_dir"), "RI");
  EXPECT_EQ(std::strtod(col("t_s").c_str(), nullptr), 12.34);
  EXPECT_EQ(std::strtod(col("cop_x_mm").c_str(), nullptr), 0.1 + 0.2);
  EXPECT_EQ(std::strtod(col("cop_y_mm").c_str(), nullptr), -1.0 / 3.0);
  EXPECT_EQ(std::strtod(col("c_ap").c_str(), nullptr), -0.123456789012345678);
  EXPECT_EQ(std::strtod(col("walker_x_n").c_str(), nullptr), 1e-17);
  EXPECT_EQ(col("pw_r_gs"), "7");
  std::filesystem::remove(path);
}

TEST(Recorder, UnwritablePathIsAClearError) {
  const config::Profile p = config::load_profile_by_name("S1");
  try {
    CsvRecorder rec("/nonexistent-dir/x.csv", p);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-dir/x.csv"), std::string::npos);
  }
}

}  // namespace
}  // namespace stance::app
