// Headless output: PNG frames in a created directory, and stance-display itself run end to
// end on a replay file, its frames checked pixel by pixel.
#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include <cstdlib>

#include "display_fixture.hpp"
#include "telemetry/display/display_state_json.hpp"
#include "telemetry/display/frame_writer.hpp"
#include "telemetry/display/replay_source.hpp"
#include "tests/support/run_command.hpp"

namespace stance::display {
namespace {

using test::describe;
using test::is_colour;
using test::TempDir;

TEST(PngFrameWriter, CreatesTheDirectoryAndWritesNumberedLosslessFrames) {
  TempDir tmp("writer");
  const std::filesystem::path dir = tmp.path() / "nested" / "frames";
  PngFrameWriter writer(dir);
  EXPECT_TRUE(std::filesystem::is_directory(dir));
  DisplayState state = test::s1_standing_erect();
  const cv::Mat first = render_display(state);
  state.cop_mm = {100, -50};
  const cv::Mat second = render_display(state);
  EXPECT_EQ(writer.write(first), dir / "frame_000000.png");
  EXPECT_EQ(writer.write(second), dir / "frame_000001.png");
  EXPECT_EQ(writer.frames_written(), 2u);
  const cv::Mat read_back = cv::imread((dir / "frame_000001.png").string(), cv::IMREAD_COLOR);
  ASSERT_FALSE(read_back.empty());
  EXPECT_EQ(cv::norm(read_back, second, cv::NORM_INF), 0.0);
  EXPECT_EQ(PngFrameWriter::frame_name(123456), "frame_123456.png");
}

TEST(PngFrameWriter, RefusesAPathThatIsAFile) {
  TempDir tmp("writer_file");
  std::filesystem::create_directories(tmp.path());
  const std::filesystem::path file = tmp.path() / "not_a_dir";
  std::ofstream(file) << "x";
  try {
    PngFrameWriter writer(file);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
  }
}

// ---- stance-display, end to end ----

using ProcessResult = ::stance::test::CommandResult;

ProcessResult run_display(const std::string& args, const std::filesystem::path& log,
                          const std::string& env = "") {
  return ::stance::test::run_command_logged(env + " '" + std::string(STANCE_DISPLAY_EXE) + "' " + args,
                                            log);
}

// Four states with the CoP walking to the right, the last one with no valid CoP.
std::vector<DisplayState> walking_cop() {
  std::vector<DisplayState> states;
  for (int i = 0; i < 4; ++i) {
    DisplayState s = test::s1_standing_erect();
    s.cop_mm = {-20.0, 60.0 - 40.0 * i};
    states.push_back(s);
  }
  states.back().cop_valid = false;
  return states;
}

int count_frames(const std::filesystem::path& dir) {
  int n = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    n += entry.path().extension() == ".png";
  }
  return n;
}

TEST(StanceDisplay, HeadlessWritesOneFramePerReplayedStateWithTheCopWhereItWas) {
  TempDir tmp("exe");
  std::filesystem::create_directories(tmp.path());
  const auto states = walking_cop();
  write_replay(tmp.path() / "states.jsonl", states);
  const std::filesystem::path out = tmp.path() / "frames";
  const ProcessResult run = run_display("--replay '" + (tmp.path() / "states.jsonl").string() +
                                  "' --headless --out '" + out.string() +
                                  "' --rate 500 --width 400 --height 300",
                              tmp.path() / "log");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("4 frames"), std::string::npos) << run.output;
  ASSERT_EQ(count_frames(out), 4);
  const DisplayLayout layout = fit_layout(states[0].base_of_support_mm, {400, 300}, 60);
  for (std::size_t i = 0; i < states.size(); ++i) {
    const cv::Mat frame = cv::imread((out / PngFrameWriter::frame_name(i)).string());
    ASSERT_EQ(frame.size(), cv::Size(400, 300)) << "frame " << i;
    for (std::size_t j = 0; j < states.size(); ++j) {
      const cv::Point cop = to_pixel(states[j].cop_mm, layout);
      const bool expect_green = i == j && states[i].cop_valid;
      EXPECT_EQ(is_colour(frame, cop, kCop), expect_green)
          << "frame " << i << ", CoP of state " << j << ": " << describe(frame, cop);
    }
    const cv::Point target = to_pixel(states[i].current_target_mm, layout);
    EXPECT_TRUE(is_colour(frame, target, kCurrentTarget)) << describe(frame, target);
    const cv::Point forward = to_pixel(states[i].postures[1].target_mm, layout);
    EXPECT_TRUE(is_colour(frame, forward, kPostureTarget)) << describe(frame, forward);
  }
}

TEST(StanceDisplay, MaxFramesStopsEarly) {
  TempDir tmp("exe_max");
  std::filesystem::create_directories(tmp.path());
  write_replay(tmp.path() / "states.jsonl", walking_cop());
  const ProcessResult run = run_display("--replay '" + (tmp.path() / "states.jsonl").string() +
                                  "' --headless --out '" + (tmp.path() / "f").string() +
                                  "' --rate 500 --max-frames 2",
                              tmp.path() / "log");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_EQ(count_frames(tmp.path() / "f"), 2);
}

TEST(StanceDisplay, BadInputAndOptionsAreRefusedWithAReason) {
  TempDir tmp("exe_bad");
  std::filesystem::create_directories(tmp.path());
  const std::filesystem::path replay = tmp.path() / "bad.jsonl";
  std::ofstream(replay) << to_json(test::s1_standing_erect()).dump() << "\n"
                        << R"({"base_of_support_mm": [[0, 0], [1, 1]], "current_target_mm": [0, 0], "cop_valid": false})"
                        << "\n";
  ProcessResult run = run_display("--replay '" + replay.string() + "' --headless --out '" +
                            (tmp.path() / "f").string() + "'",
                        tmp.path() / "log");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.output.find("bad.jsonl:2: base_of_support_mm has 2 vertices"), std::string::npos)
      << run.output;
  EXPECT_FALSE(std::filesystem::exists(tmp.path() / "f"));  // nothing started

  write_replay(tmp.path() / "good.jsonl", walking_cop());
  const std::string good = "--replay '" + (tmp.path() / "good.jsonl").string() + "'";
  run = run_display(good + " --headless", tmp.path() / "log");
  EXPECT_NE(run.exit_code, 0);
  EXPECT_NE(run.output.find("--headless needs --out DIR"), std::string::npos) << run.output;
  run = run_display(good + " --headless --out x --fullscreen", tmp.path() / "log");
  EXPECT_NE(run.exit_code, 0);
  EXPECT_NE(run.output.find("--fullscreen"), std::string::npos) << run.output;
  run = run_display(good + " --headless --out x --rate 0", tmp.path() / "log");
  EXPECT_NE(run.exit_code, 0);
  // A window with no display server: a clear error instead of HighGUI aborting.
  run = run_display(good, tmp.path() / "log", "env -u DISPLAY -u WAYLAND_DISPLAY");
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_NE(run.output.find("no display server"), std::string::npos) << run.output;
}

// The window path (HighGUI, full screen) on a virtual X server: it must open, draw every
// state and close by itself. Skipped where xvfb-run is not installed (scripts/bootstrap
// installs it).
TEST(StanceDisplay, FullScreenWindowRunsOnAVirtualDisplay) {
  if (std::system("command -v xvfb-run > /dev/null 2>&1") != 0) {
    GTEST_SKIP() << "xvfb-run is not installed";
  }
  TempDir tmp("exe_window");
  std::filesystem::create_directories(tmp.path());
  write_replay(tmp.path() / "states.jsonl", walking_cop());
  const ProcessResult run =
      run_display("--replay '" + (tmp.path() / "states.jsonl").string() +
                      "' --fullscreen --rate 20",
                  tmp.path() / "log", "xvfb-run -a -s '-screen 0 1024x768x24'");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("stance-display: 4 frames"), std::string::npos) << run.output;
}

}  // namespace
}  // namespace stance::display
