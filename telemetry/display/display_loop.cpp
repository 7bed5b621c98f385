#include "telemetry/display/display_loop.hpp"

#include <chrono>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>

#include "telemetry/display/layout.hpp"
#include "telemetry/display/render.hpp"

namespace stance::display {
namespace {

std::string number(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

}  // namespace

LoopResult run_display_loop(DisplayStateSource& source, FrameSink& sink, const LoopOptions& options,
                            const std::atomic<bool>& stop, std::ostream& log) {
  if (!std::isfinite(options.rate_hz) || options.rate_hz <= 0.0 ||
      options.rate_hz > kMaxRateHz) {
    throw std::invalid_argument("rate = " + number(options.rate_hz) + " Hz: must be > 0 and <= " +
                                number(kMaxRateHz));
  }
  if (options.first_state_timeout_s &&
      !(std::isfinite(*options.first_state_timeout_s) && *options.first_state_timeout_s > 0.0)) {
    throw std::invalid_argument("first_state_timeout_s = " +
                                number(*options.first_state_timeout_s) +
                                ": must be finite and > 0");
  }
  if (options.max_frames && *options.max_frames == 0) {
    throw std::invalid_argument("max_frames = 0: must be at least 1");
  }
  using Clock = std::chrono::steady_clock;
  const auto period = std::chrono::duration_cast<Clock::duration>(
      std::chrono::duration<double>(1.0 / options.rate_hz));

  LoopResult result;
  std::optional<DisplayState> last_good;
  std::string last_error;
  const auto start = Clock::now();
  auto next_tick = start;
  while (!stop.load(std::memory_order_relaxed) && !source.finished()) {
    if (std::optional<DisplayState> state = source.next()) {
      if (std::string error = validate(*state); error.empty()) {
        last_good = std::move(state);
        last_error.clear();
      } else {
        ++result.states_rejected;
        if (error != last_error) {
          log << "stance-display: ignoring an invalid display state from " << source.describe()
              << ": " << error << '\n';
          last_error = std::move(error);
        }
      }
    }
    bool keep_going = true;
    if (last_good) {
      keep_going = sink.show(render_display(
          *last_good, fit_layout(last_good->base_of_support_mm, options.image_px,
                                 options.margin_px)));
      ++result.frames_shown;
    } else {
      const double waited_s = std::chrono::duration<double>(Clock::now() - start).count();
      if (options.first_state_timeout_s && waited_s >= *options.first_state_timeout_s) {
        throw NoDisplayStateError("no valid display state from " + source.describe() +
                                 " within " + number(*options.first_state_timeout_s) + " s");
      }
      keep_going = sink.idle();
    }
    if (!keep_going) {
      result.stopped_by_viewer = true;
      break;
    }
    if (options.max_frames && result.frames_shown >= *options.max_frames) break;
    // Fixed-rate ticks; after a stall (a slow disk), start afresh rather than burst to catch up.
    next_tick += period;
    const auto now = Clock::now();
    if (next_tick < now) next_tick = now;
    std::this_thread::sleep_until(next_tick);
  }
  return result;
}

}  // namespace stance::display
