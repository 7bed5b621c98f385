#include "telemetry/display/render.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <stdexcept>

namespace stance::display {
namespace {

// Width of the red ring round a clamped CoP, and its gap to the green disc.
constexpr int kIndicatorGapPx = 2;
constexpr int kIndicatorWidthPx = 4;

void draw_disc(cv::Mat& image, cv::Point center, int radius, const cv::Scalar& colour) {
  cv::circle(image, center, radius, colour, cv::FILLED, cv::LINE_AA);
}

}  // namespace

CopMarker cop_marker(Vec2 cop_mm, const DisplayLayout& layout) {
  CopMarker marker;
  marker.radius_px = radius_px(layout.cop_radius_mm, layout);
  const cv::Point exact = to_pixel(cop_mm, layout);
  const int w = layout.image_px.width;
  const int h = layout.image_px.height;
  const int r = marker.radius_px;
  const bool fits = exact.x >= r && exact.x <= w - 1 - r && exact.y >= r && exact.y <= h - 1 - r;
  if (fits) {
    marker.center_px = exact;
    return marker;
  }
  // Off the image: keep the disc and its red ring whole, on the border nearest the CoP.
  const int inset = r + kIndicatorGapPx + kIndicatorWidthPx;
  const auto clamp_axis = [inset](int v, int size) {
    if (size - 1 - inset < inset) return size / 2;  // image smaller than the marker
    return std::clamp(v, inset, size - 1 - inset);
  };
  marker.center_px = {clamp_axis(exact.x, w), clamp_axis(exact.y, h)};
  marker.clamped = true;
  return marker;
}

cv::Mat render_display(const DisplayState& state, const DisplayLayout& layout) {
  if (const std::string error = validate(state); !error.empty()) {
    throw std::invalid_argument("render_display: " + error);
  }
  if (layout.image_px.width < 1 || layout.image_px.height < 1 || !(layout.px_per_mm > 0.0)) {
    throw std::invalid_argument("render_display: layout has an empty image or px_per_mm <= 0");
  }
  cv::Mat image(layout.image_px, CV_8UC3, kBackground);

  std::vector<cv::Point> outline;
  outline.reserve(state.base_of_support_mm.size());
  for (const Vec2& v : state.base_of_support_mm) outline.push_back(to_pixel(v, layout));
  cv::polylines(image, outline, /*isClosed=*/true, kOutline, layout.outline_thickness_px,
                cv::LINE_AA);

  for (const PostureTarget& p : state.postures) {
    draw_disc(image, to_pixel(p.target_mm, layout), radius_px(p.tolerance_mm, layout),
              kPostureTarget);
  }
  draw_disc(image, to_pixel(state.current_target_mm, layout),
            radius_px(layout.current_target_radius_mm, layout), kCurrentTarget);

  if (state.cop_valid) {
    const CopMarker cop = cop_marker(state.cop_mm, layout);
    if (cop.clamped) {
      cv::circle(image, cop.center_px, cop.radius_px + kIndicatorGapPx + kIndicatorWidthPx / 2,
                 kOffScreenIndicator, kIndicatorWidthPx, cv::LINE_AA);
    }
    draw_disc(image, cop.center_px, cop.radius_px, kCop);
  }

  if (!state.state.empty()) {
    // Sized to the image so it stays readable full-screen and small in a thumbnail.
    const double font_scale = std::max(0.4, layout.image_px.height / 1000.0);
    const int thickness = std::max(1, static_cast<int>(font_scale * 2.0));
    const int baseline_y = static_cast<int>(30 * font_scale) + 4;
    cv::putText(image, state.state, {8, baseline_y}, cv::FONT_HERSHEY_SIMPLEX, font_scale,
                kStateText, thickness, cv::LINE_AA);
  }
  return image;
}

cv::Mat render_display(const DisplayState& state, cv::Size image_px) {
  if (const std::string error = validate(state); !error.empty()) {
    throw std::invalid_argument("render_display: " + error);
  }
  return render_display(state, fit_layout(state.base_of_support_mm, image_px,
                                          DisplayLayout{}.margin_px));
}

}  // namespace stance::display
