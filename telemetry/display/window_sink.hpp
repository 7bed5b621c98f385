#pragma once
// On-screen sink of stance-display: an OpenCV HighGUI window in front of the subject,
// optionally full-screen. HighGUI aborts the process when there is no display server, so the
// constructor checks for one first and throws instead.
#include <string>

#include "telemetry/display/display_loop.hpp"

namespace stance::display {

// True when an X11 or Wayland display is named in the environment (DISPLAY, WAYLAND_DISPLAY).
bool display_server_available();

class WindowSink final : public FrameSink {
 public:
  // Throws std::runtime_error when no display server is available.
  WindowSink(std::string title, bool fullscreen, cv::Size image_px);
  ~WindowSink() override;
  WindowSink(const WindowSink&) = delete;
  WindowSink& operator=(const WindowSink&) = delete;

  bool show(const cv::Mat& frame) override;  // false: 'q', Esc, or the window was closed
  bool idle() override;                      // shows "waiting for the display state"

 private:
  bool poll_viewer();
  std::string title_;
  cv::Mat waiting_frame_;
};

}  // namespace stance::display
