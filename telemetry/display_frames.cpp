#include "telemetry/display_frames.hpp"

#include <stdexcept>

#if STANCE_TELEMETRY_HAVE_RENDERER
#include "telemetry/display/jpeg.hpp"
#include "telemetry/display/render.hpp"
#include "telemetry/display_convert.hpp"
#endif

namespace stance::telemetry {

#if STANCE_TELEMETRY_HAVE_RENDERER

bool jpeg_frames_supported() { return true; }

std::vector<std::uint8_t> render_jpeg(const msg::DisplayState& state, int size_px, int quality) {
  const cv::Mat image = display::render_display(to_display_state(state), cv::Size(size_px, size_px));
  return display::encode_jpeg(image, quality);
}

#else

bool jpeg_frames_supported() { return false; }

std::vector<std::uint8_t> render_jpeg(const msg::DisplayState&, int, int) {
  throw std::logic_error(
      "JPEG display frames need the display renderer (OpenCV, telemetry/display/), which this "
      "build does not have");
}

#endif

}  // namespace stance::telemetry
