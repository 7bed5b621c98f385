#pragma once
// The frame loop of stance-display: at a fixed rate, take a state from the source, render it
// and hand the frame to a sink (a window or numbered PNG files). Knows nothing of DDS or of
// which sink it feeds.
#include <opencv2/core/mat.hpp>

#include <atomic>
#include <cstddef>
#include <optional>
#include <ostream>
#include <stdexcept>

#include "telemetry/display/frame_writer.hpp"
#include "telemetry/display/state_source.hpp"

namespace stance::display {

class FrameSink {
 public:
  virtual ~FrameSink() = default;
  // Shows or stores one rendered frame. False: the viewer asked to stop (closed the window).
  virtual bool show(const cv::Mat& frame) = 0;
  // Called on a frame tick while no state has arrived yet. False: the viewer asked to stop.
  virtual bool idle() = 0;
};

// Headless sink: every frame becomes the next PNG of a PngFrameWriter; idle ticks write
// nothing, so frame files only ever show real states.
class PngSink final : public FrameSink {
 public:
  explicit PngSink(std::filesystem::path directory) : writer_(std::move(directory)) {}
  bool show(const cv::Mat& frame) override {
    writer_.write(frame);
    return true;
  }
  bool idle() override { return true; }
  const PngFrameWriter& writer() const { return writer_; }

 private:
  PngFrameWriter writer_;
};

struct LoopOptions {
  double rate_hz = 30.0;                  // frames per second, 0 < rate <= kMaxRateHz
  std::optional<std::size_t> max_frames;  // stop after this many frames shown; none: run on
  // Give up (std::runtime_error) when no valid state came within this long; none: wait on.
  std::optional<double> first_state_timeout_s;
  cv::Size image_px{800, 800};
  int margin_px = 60;
};
constexpr double kMaxRateHz = 1000.0;

// Thrown when first_state_timeout_s passes without a valid state (nothing is publishing).
class NoDisplayStateError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct LoopResult {
  std::size_t frames_shown = 0;
  std::size_t states_rejected = 0;  // invalid states from the source (the last good one stayed)
  bool stopped_by_viewer = false;
};

// Runs until `stop` is set, the source is finished, the sink asks to stop, or max_frames
// frames were shown. An invalid state is reported on `log` (once per distinct message) and
// the last valid state is drawn instead. Throws std::invalid_argument for bad options,
// NoDisplayStateError when first_state_timeout_s passes without a valid state, and lets a
// sink's write error (std::runtime_error) through.
LoopResult run_display_loop(DisplayStateSource& source, FrameSink& sink, const LoopOptions& options,
                            const std::atomic<bool>& stop, std::ostream& log);

}  // namespace stance::display
