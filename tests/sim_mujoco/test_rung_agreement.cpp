// Issue 13 "It must show": rung 1 and rung 2 agree where they should. The same `stance run`
// (S1, seed 1, feedback, the built-in session with its 12 profile pulls) stands on both; the
// CoP response to each pull has the same sign on both and is within a factor of two; quiet
// sway is 0.5-15 mm RMS on both. Runs the real session (app::run_session) and reads back its
// recordings (app::Recording).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include <unistd.h>

#include "app/recording_file.hpp"
#include "app/run_command.hpp"

namespace stance {
namespace {

namespace fs = std::filesystem;

struct PullResponse {
  double t_s;
  std::string direction;
  double along_mm;  // peak CoP change along the pull's axis in the 1.5 s after it starts
};

struct Session {
  app::Recording recording;
  std::vector<PullResponse> pulls;
};

Session run(const std::string& model) {
  // One directory per test and process: ctest runs this binary's tests in parallel.
  const fs::path dir = fs::temp_directory_path() /
                       ("stance_rungs_" + model + "_" +
                        ::testing::UnitTest::GetInstance()->current_test_info()->name() + "_" +
                        std::to_string(::getpid()));
  fs::create_directories(dir);
  app::RunOptions o;
  o.subject = std::string(STANCE_SOURCE_DIR) + "/config/subjects/S1.toml";
  o.seed = 1;
  o.quiet = true;
  o.telemetry.disable = true;
  o.model = sim::parse_subject_model(model);
  o.record_file = (dir / "session.csv").string();
  o.summary_json_file = (dir / "summary.json").string();
  EXPECT_EQ(app::run_session(o), 0) << model;
  Session s{app::Recording::load(o.record_file), {}};
  const auto& t = s.recording.numbers("t_s");
  const auto& pull_n = s.recording.numbers("pull_n");
  const auto& dir_text = s.recording.text("pull_dir");
  const auto& x = s.recording.numbers("cop_x_mm");
  const auto& y = s.recording.numbers("cop_y_mm");
  for (std::size_t i = 30; i < t.size(); ++i) {
    if (!(pull_n[i] > 0.0 && pull_n[i - 1] == 0.0)) continue;
    const std::string d = dir_text[i];
    const bool ap = d == "FO" || d == "BA";
    const auto& c = ap ? x : y;
    double before = 0.0;
    for (std::size_t k = i - 30; k < i; ++k) before += c[k] / 30.0;  // the 0.3 s before
    double peak = 0.0;
    for (std::size_t k = i; k < std::min(t.size(), i + 150); ++k) {
      if (std::abs(c[k] - before) > std::abs(peak)) peak = c[k] - before;
    }
    s.pulls.push_back({t[i], d, peak});
  }
  return s;
}

TEST(RungAgreement, S1StandsOnBothAndRespondsAlikeToEachPull) {
  const Session two = run("two-plane");
  const Session three = run("3d");
  ASSERT_EQ(two.pulls.size(), 12u);
  ASSERT_EQ(three.pulls.size(), two.pulls.size());
  for (std::size_t i = 0; i < two.pulls.size(); ++i) {
    const PullResponse& a = two.pulls[i];
    const PullResponse& b = three.pulls[i];
    ASSERT_EQ(a.direction, b.direction);
    // The expected sign from the pull's direction: FO and LE move the CoP to +x / +y.
    const double expected = (a.direction == "FO" || a.direction == "LE") ? 1.0 : -1.0;
    EXPECT_GT(a.along_mm * expected, 0.0) << "two-plane, pull " << i << " " << a.direction;
    EXPECT_GT(b.along_mm * expected, 0.0) << "3d, pull " << i << " " << b.direction;
    const double ratio = b.along_mm / a.along_mm;
    EXPECT_GT(ratio, 0.5) << "pull " << i << " " << a.direction << ": " << a.along_mm << " vs "
                          << b.along_mm << " mm";
    EXPECT_LT(ratio, 2.0) << "pull " << i << " " << a.direction << ": " << a.along_mm << " vs "
                          << b.along_mm << " mm";
  }
}

TEST(RungAgreement, QuietSwayIsHalfAMillimetreToFifteen) {
  for (const char* model : {"two-plane", "3d"}) {
    const Session s = run(model);
    // Quiet standing before the first pull: from 2 s after the rise to the first pull.
    const auto& t = s.recording.numbers("t_s");
    const auto& x = s.recording.numbers("cop_x_mm");
    const auto& y = s.recording.numbers("cop_y_mm");
    const double from = 6.0, to = s.pulls.empty() ? 14.0 : s.pulls.front().t_s;
    double mx = 0, my = 0, n = 0;
    for (std::size_t i = 0; i < t.size(); ++i) {
      if (t[i] >= from && t[i] < to) mx += x[i], my += y[i], n += 1;
    }
    ASSERT_GT(n, 100) << model;
    mx /= n, my /= n;
    double ss = 0;
    for (std::size_t i = 0; i < t.size(); ++i) {
      if (t[i] >= from && t[i] < to) ss += (x[i] - mx) * (x[i] - mx) + (y[i] - my) * (y[i] - my);
    }
    const double rms = std::sqrt(ss / n);
    EXPECT_GT(rms, 0.5) << model;
    EXPECT_LT(rms, 15.0) << model;
  }
}

}  // namespace
}  // namespace stance
