#include "telemetry/display/window_sink.hpp"

#include <opencv2/highgui.hpp>
#include <opencv2/imgproc.hpp>

#include <cstdlib>
#include <stdexcept>

#include "telemetry/display/render.hpp"

namespace stance::display {
namespace {

bool env_set(const char* name) {
  const char* value = std::getenv(name);
  return value != nullptr && *value != '\0';
}

}  // namespace

bool display_server_available() { return env_set("DISPLAY") || env_set("WAYLAND_DISPLAY"); }

WindowSink::WindowSink(std::string title, bool fullscreen, cv::Size image_px)
    : title_(std::move(title)), waiting_frame_(image_px, CV_8UC3, kBackground) {
  if (!display_server_available()) {
    throw std::runtime_error(
        "no display server (DISPLAY and WAYLAND_DISPLAY are unset): use --headless --out DIR");
  }
  cv::putText(waiting_frame_, "waiting for the display state",
              {image_px.width / 10, image_px.height / 2}, cv::FONT_HERSHEY_SIMPLEX,
              image_px.width / 800.0, kStateText, 2, cv::LINE_AA);
  // WINDOW_NORMAL lets the frame scale to the screen; KEEPRATIO keeps circles round.
  cv::namedWindow(title_, cv::WINDOW_NORMAL | cv::WINDOW_KEEPRATIO);
  if (fullscreen) {
    cv::setWindowProperty(title_, cv::WND_PROP_FULLSCREEN, cv::WINDOW_FULLSCREEN);
  } else {
    cv::resizeWindow(title_, image_px.width, image_px.height);
  }
}

WindowSink::~WindowSink() {
  try {
    cv::destroyWindow(title_);
  } catch (const cv::Exception&) {
    // The viewer already closed it; nothing left to release.
  }
}

bool WindowSink::poll_viewer() {
  const int key = cv::waitKey(1);
  if (key == 'q' || key == 'Q' || key == 27) return false;
  return cv::getWindowProperty(title_, cv::WND_PROP_VISIBLE) >= 1.0;
}

bool WindowSink::show(const cv::Mat& frame) {
  cv::imshow(title_, frame);
  return poll_viewer();
}

bool WindowSink::idle() {
  cv::imshow(title_, waiting_frame_);
  return poll_viewer();
}

}  // namespace stance::display
