#include "telemetry/display/layout.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace stance::display {

DisplayLayout fit_layout(const std::vector<Vec2>& base_of_support_mm, cv::Size image_px,
                         int margin_px) {
  if (base_of_support_mm.size() < 3) {
    throw std::invalid_argument("fit_layout: base_of_support_mm has " +
                                std::to_string(base_of_support_mm.size()) +
                                " vertices: a polygon needs at least 3");
  }
  if (margin_px < 0) {
    throw std::invalid_argument("fit_layout: margin_px = " + std::to_string(margin_px) +
                                ": must be >= 0");
  }
  if (image_px.width - 2 * margin_px < 1 || image_px.height - 2 * margin_px < 1) {
    throw std::invalid_argument("fit_layout: image " + std::to_string(image_px.width) + "x" +
                                std::to_string(image_px.height) + " px leaves no room inside a " +
                                std::to_string(margin_px) + " px margin");
  }
  double x_min = base_of_support_mm.front().x, x_max = x_min;
  double y_min = base_of_support_mm.front().y, y_max = y_min;
  for (const Vec2& v : base_of_support_mm) {
    if (!std::isfinite(v.x) || !std::isfinite(v.y)) {
      throw std::invalid_argument("fit_layout: base_of_support_mm has a non-finite vertex");
    }
    x_min = std::min(x_min, v.x);
    x_max = std::max(x_max, v.x);
    y_min = std::min(y_min, v.y);
    y_max = std::max(y_max, v.y);
  }
  const double x_span = x_max - x_min;  // vertical on screen
  const double y_span = y_max - y_min;  // horizontal on screen
  if (!(x_span > 0.0) || !(y_span > 0.0)) {
    throw std::invalid_argument(
        "fit_layout: base_of_support_mm has no extent in x or y (a point or a line)");
  }
  DisplayLayout layout;
  layout.image_px = image_px;
  layout.margin_px = margin_px;
  layout.center_mm = {(x_min + x_max) / 2.0, (y_min + y_max) / 2.0};
  layout.px_per_mm = std::min((image_px.width - 2.0 * margin_px) / y_span,
                              (image_px.height - 2.0 * margin_px) / x_span);
  return layout;
}

cv::Point2d to_pixel_exact(Vec2 mm, const DisplayLayout& layout) {
  // x anterior is up, y left is left: both screen axes run opposite to the design axes.
  return {layout.image_px.width / 2.0 - (mm.y - layout.center_mm.y) * layout.px_per_mm,
          layout.image_px.height / 2.0 - (mm.x - layout.center_mm.x) * layout.px_per_mm};
}

cv::Point to_pixel(Vec2 mm, const DisplayLayout& layout) {
  if (!std::isfinite(mm.x) || !std::isfinite(mm.y)) {
    throw std::invalid_argument("to_pixel: the point is not finite");
  }
  const cv::Point2d p = to_pixel_exact(mm, layout);
  const auto saturate = [](double v) {
    return static_cast<int>(std::lround(std::clamp(v, -double{kPixelLimit}, double{kPixelLimit})));
  };
  return {saturate(p.x), saturate(p.y)};
}

int radius_px(double radius_mm, const DisplayLayout& layout) {
  if (!std::isfinite(radius_mm)) return layout.min_radius_px;
  const double px = std::clamp(radius_mm * layout.px_per_mm, 0.0, double{kPixelLimit});
  return std::max(layout.min_radius_px, static_cast<int>(std::lround(px)));
}

}  // namespace stance::display
