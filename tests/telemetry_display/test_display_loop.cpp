#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "display_fixture.hpp"
#include "telemetry/display/display_loop.hpp"
#include "telemetry/display/replay_source.hpp"

namespace stance::display {
namespace {

// Keeps every frame; asks to stop after `stop_after` frames if set.
class RecordingSink final : public FrameSink {
 public:
  bool show(const cv::Mat& frame) override {
    frames.push_back(frame.clone());
    return !stop_after || frames.size() < *stop_after;
  }
  bool idle() override {
    ++idle_ticks;
    return !stop_after_idle || idle_ticks < *stop_after_idle;
  }
  std::vector<cv::Mat> frames;
  int idle_ticks = 0;
  std::optional<std::size_t> stop_after;
  std::optional<int> stop_after_idle;
};

LoopOptions fast() {
  LoopOptions options;
  options.rate_hz = kMaxRateHz;
  options.image_px = {320, 240};
  options.margin_px = 30;
  return options;
}

std::vector<DisplayState> three_states() {
  std::vector<DisplayState> states(3, test::s1_standing_erect());
  states[1].cop_mm = {100, 0};
  states[2].cop_mm = {150, -100};
  return states;
}

TEST(DisplayLoop, ShowsEachReplayedStateOnceAndStopsAtTheEnd) {
  ReplaySource source(three_states());
  RecordingSink sink;
  std::atomic<bool> stop{false};
  std::ostringstream log;
  const LoopResult result = run_display_loop(source, sink, fast(), stop, log);
  EXPECT_EQ(result.frames_shown, 3u);
  ASSERT_EQ(sink.frames.size(), 3u);
  const auto states = three_states();
  const DisplayLayout layout = fit_layout(states[0].base_of_support_mm, {320, 240}, 30);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_TRUE(test::is_colour(sink.frames[i], to_pixel(states[i].cop_mm, layout), kCop))
        << "frame " << i;
  }
  EXPECT_FALSE(result.stopped_by_viewer);
}

TEST(DisplayLoop, MaxFramesAndTheViewerAndTheStopFlagEndIt) {
  {
    ReplaySource source(three_states());
    RecordingSink sink;
    std::atomic<bool> stop{false};
    std::ostringstream log;
    LoopOptions options = fast();
    options.max_frames = 2;
    EXPECT_EQ(run_display_loop(source, sink, options, stop, log).frames_shown, 2u);
  }
  {
    ReplaySource source(three_states());
    RecordingSink sink;
    sink.stop_after = 1;
    std::atomic<bool> stop{false};
    std::ostringstream log;
    const LoopResult result = run_display_loop(source, sink, fast(), stop, log);
    EXPECT_EQ(result.frames_shown, 1u);
    EXPECT_TRUE(result.stopped_by_viewer);
  }
  {
    ReplaySource source(three_states());
    RecordingSink sink;
    std::atomic<bool> stop{true};
    std::ostringstream log;
    EXPECT_EQ(run_display_loop(source, sink, fast(), stop, log).frames_shown, 0u);
  }
}

TEST(DisplayLoop, ALiveSourceIdlesUntilTheFirstStateThenHoldsTheLatest) {
  LatestStateSource source("test mailbox");
  RecordingSink sink;
  sink.stop_after_idle = 3;
  std::atomic<bool> stop{false};
  std::ostringstream log;
  LoopResult result = run_display_loop(source, sink, fast(), stop, log);
  EXPECT_EQ(result.frames_shown, 0u);
  EXPECT_EQ(sink.idle_ticks, 3);

  DisplayState state = test::s1_standing_erect();
  state.cop_mm = {120, 40};
  std::thread listener([&] { source.put(state); });  // as a DDS listener thread would
  listener.join();
  EXPECT_EQ(source.received(), 1u);
  RecordingSink held;
  LoopOptions options = fast();
  options.max_frames = 3;
  result = run_display_loop(source, held, options, stop, log);
  ASSERT_EQ(held.frames.size(), 3u);
  const DisplayLayout layout = fit_layout(state.base_of_support_mm, {320, 240}, 30);
  for (const cv::Mat& frame : held.frames) {
    EXPECT_TRUE(test::is_colour(frame, to_pixel(state.cop_mm, layout), kCop));
  }
}

TEST(DisplayLoop, AnInvalidFirstStateIsReportedOnceAndNothingIsDrawn) {
  LatestStateSource source("test mailbox");
  DisplayState bad = test::s1_standing_erect();
  bad.cop_mm = {std::nan(""), 0};
  source.put(bad);
  RecordingSink sink;
  sink.stop_after_idle = 2;  // no good state yet: the loop idles until the viewer quits
  std::atomic<bool> stop{false};
  std::ostringstream log;
  const LoopResult result = run_display_loop(source, sink, fast(), stop, log);
  EXPECT_EQ(result.frames_shown, 0u);
  EXPECT_EQ(result.states_rejected, 2u);
  const std::string text = log.str();
  EXPECT_NE(text.find("test mailbox: cop_mm = [nan, 0]"), std::string::npos) << text;
  EXPECT_EQ(text.find("cop_mm", text.find("cop_mm") + 1), std::string::npos)
      << "reported once, not once per frame: " << text;
}

TEST(DisplayLoop, AnInvalidStateAfterAGoodOneKeepsTheGoodFrame) {
  DisplayState good = test::s1_standing_erect();
  DisplayState bad = good;
  bad.current_target_mm = {INFINITY, 0};
  // A replay validates on load, so feed the bad state through a live mailbox that changes.
  class Sequence final : public DisplayStateSource {
   public:
    Sequence(DisplayState a, DisplayState b) : a_(std::move(a)), b_(std::move(b)) {}
    std::optional<DisplayState> next() override { return calls_++ == 0 ? a_ : b_; }
    bool finished() const override { return calls_ >= 3; }
    std::string describe() const override { return "sequence"; }

   private:
    DisplayState a_, b_;
    int calls_ = 0;
  } source(good, bad);
  RecordingSink sink;
  std::atomic<bool> stop{false};
  std::ostringstream log;
  const LoopResult result = run_display_loop(source, sink, fast(), stop, log);
  ASSERT_EQ(result.frames_shown, 3u);
  EXPECT_EQ(result.states_rejected, 2u);
  EXPECT_EQ(cv::norm(sink.frames[0], sink.frames[2], cv::NORM_INF), 0.0);
  EXPECT_NE(log.str().find("current_target_mm = [inf, 0]"), std::string::npos) << log.str();
}

TEST(DisplayLoop, GivesUpWhenNoStateComesWithinTheTimeout) {
  LatestStateSource source("silent mailbox");
  RecordingSink sink;
  std::atomic<bool> stop{false};
  std::ostringstream log;
  LoopOptions options = fast();
  options.first_state_timeout_s = 0.05;
  try {
    run_display_loop(source, sink, options, stop, log);
    FAIL() << "expected NoDisplayStateError";
  } catch (const NoDisplayStateError& e) {
    EXPECT_NE(std::string(e.what()).find("no valid display state from silent mailbox within 0.05 s"),
              std::string::npos)
        << e.what();
  }
  EXPECT_GT(sink.idle_ticks, 0);
  // A state that arrives in time is drawn and the timeout no longer matters.
  source.put(test::s1_standing_erect());
  options.max_frames = 2;
  EXPECT_EQ(run_display_loop(source, sink, options, stop, log).frames_shown, 2u);
}

TEST(DisplayLoop, BadOptionsAreRefused) {
  ReplaySource source(three_states());
  RecordingSink sink;
  std::atomic<bool> stop{false};
  std::ostringstream log;
  LoopOptions options = fast();
  options.rate_hz = 0;
  EXPECT_THROW(run_display_loop(source, sink, options, stop, log), std::invalid_argument);
  options.rate_hz = kMaxRateHz * 2;
  EXPECT_THROW(run_display_loop(source, sink, options, stop, log), std::invalid_argument);
  options = fast();
  options.max_frames = 0;
  EXPECT_THROW(run_display_loop(source, sink, options, stop, log), std::invalid_argument);
  options = fast();
  options.first_state_timeout_s = -1;
  EXPECT_THROW(run_display_loop(source, sink, options, stop, log), std::invalid_argument);
}

TEST(ReplaySource, RejectsAnEmptyOrUnreadableFile) {
  test::TempDir tmp("replay");
  std::filesystem::create_directories(tmp.path());
  std::ofstream(tmp.path() / "empty.jsonl") << "# only a comment\n\n";
  EXPECT_THROW(ReplaySource(tmp.path() / "empty.jsonl"), std::runtime_error);
  EXPECT_THROW(ReplaySource(tmp.path() / "missing.jsonl"), std::runtime_error);
  std::ofstream(tmp.path() / "garbage.jsonl") << "{not json\n";
  try {
    ReplaySource source(tmp.path() / "garbage.jsonl");
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("garbage.jsonl:1: not JSON"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace stance::display
