// stance-display on its live source: a DisplayState published on rt/stance/display (pinned to
// 127.0.0.1) becomes PNG frames whose pixels show it; with nothing published it gives up
// after --wait. Runs the real executable in another process.
#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <unistd.h>

#include <cstdlib>

#include "display_fixture.hpp"
#include "telemetry/display/frame_writer.hpp"
#include "telemetry/idl/TelemetryPubSubTypes.h"
#include "telemetry/participant.hpp"
#include "telemetry/topics.hpp"
#include "tests/support/run_command.hpp"

namespace stance::display {
namespace {

using test::describe;
using test::is_colour;
using test::TempDir;

// A domain of its own per test process, so that concurrent test runs do not see each other.
int test_domain() { return 150 + static_cast<int>(::getpid() % 80); }

msg::Vec2Mm mm(Vec2 v) {
  msg::Vec2Mm m;
  m.x(v.x);
  m.y(v.y);
  return m;
}

msg::DisplayState to_message(const DisplayState& s) {
  msg::DisplayState m;
  m.state(s.state);
  for (const Vec2& v : s.base_of_support_mm) m.base_of_support_mm().push_back(mm(v));
  for (const PostureTarget& p : s.postures) {
    msg::PostureTarget t;
    t.name(p.name);
    t.target_mm(mm(p.target_mm));
    t.tolerance_mm(p.tolerance_mm);
    m.postures().push_back(t);
  }
  m.current_target_mm(mm(s.current_target_mm));
  m.cop_valid(s.cop_valid);
  m.cop_mm(mm(s.cop_mm));
  return m;
}

using ProcessResult = ::stance::test::CommandResult;

ProcessResult run_display(const std::string& args, const std::filesystem::path& log) {
  return ::stance::test::run_command_logged("'" + std::string(STANCE_DISPLAY_EXE) +
                                                "' --transport loopback --domain " +
                                                std::to_string(test_domain()) + " " + args,
                                            log);
}

TEST(StanceDisplayDds, DrawsThePublishedStateEvenWhenStartedAfterIt) {
  TempDir tmp("dds");
  std::filesystem::create_directories(tmp.path());
  telemetry::ParticipantConfig config;
  config.domain_id = test_domain();
  config.transport = telemetry::Transport::loopback;
  config.name = "display-test-publisher";
  telemetry::Participant participant(config);
  auto* writer = participant.create_writer<msg::DisplayStatePubSubType>(
      telemetry::topic::kDisplay, telemetry::latched_writer_qos(1));
  ASSERT_NE(writer, nullptr);
  DisplayState state = test::s1_standing_erect();
  state.cop_mm = {130, -70};
  state.current_target_mm = {60, -30};
  msg::DisplayState message = to_message(state);
  ASSERT_TRUE(writer->write(&message));

  // Transient-local: the display joins after the sample was written and still gets it.
  const std::filesystem::path out = tmp.path() / "frames";
  const ProcessResult run = run_display("--headless --out '" + out.string() +
                                            "' --max-frames 2 --rate 20 --wait 20 --width 400 "
                                            "--height 400",
                                        tmp.path() / "log");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const DisplayLayout layout = fit_layout(state.base_of_support_mm, {400, 400}, 60);
  for (std::size_t i = 0; i < 2; ++i) {
    const cv::Mat frame = cv::imread((out / PngFrameWriter::frame_name(i)).string());
    ASSERT_EQ(frame.size(), cv::Size(400, 400)) << "frame " << i << "\n" << run.output;
    const cv::Point cop = to_pixel(state.cop_mm, layout);
    EXPECT_TRUE(is_colour(frame, cop, kCop)) << describe(frame, cop);
    const cv::Point target = to_pixel(state.current_target_mm, layout);
    EXPECT_TRUE(is_colour(frame, target, kCurrentTarget)) << describe(frame, target);
    const cv::Point erect = to_pixel(state.postures[0].target_mm, layout);
    EXPECT_TRUE(is_colour(frame, erect, kPostureTarget)) << describe(frame, erect);
  }
}

TEST(StanceDisplayDds, GivesUpAfterWaitWhenNothingIsPublished) {
  TempDir tmp("dds_silent");
  std::filesystem::create_directories(tmp.path());
  const ProcessResult run = run_display(
      "--headless --out '" + (tmp.path() / "frames").string() + "' --wait 1", tmp.path() / "log");
  EXPECT_EQ(run.exit_code, 3) << run.output;
  EXPECT_NE(run.output.find("no valid display state from DDS rt/stance/display"),
            std::string::npos)
      << run.output;
  EXPECT_TRUE(std::filesystem::is_empty(tmp.path() / "frames"));
}

}  // namespace
}  // namespace stance::display
