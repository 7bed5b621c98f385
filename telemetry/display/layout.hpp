#pragma once
// Where design-frame millimetres land on the screen of the CoP target display.
//
// The subject faces the screen, so the screen is a top view seen from behind the subject:
// anterior (+x) is up and the subject's left (+y) is to the left:
//   screen_x = image_width / 2  - (y - center_mm.y) * px_per_mm
//   screen_y = image_height / 2 - (x - center_mm.x) * px_per_mm
// fit_layout() centres the base of support's bounding box in the image and picks the largest
// px_per_mm that keeps it margin_px away from every edge (the margin leaves room for target
// circles on the outline and for a CoP a little outside it).
#include <opencv2/core/types.hpp>

#include <vector>

#include "core/geometry.hpp"

namespace stance::display {

struct DisplayLayout {
  cv::Size image_px{800, 800};
  int margin_px = 60;
  Vec2 center_mm;          // design-frame point drawn at the image centre
  double px_per_mm = 1.0;  // same scale on both axes, so circles stay circles
  // Circle sizes in mm, so that they keep their size relative to the base of support on any
  // screen. A posture target's yellow radius is its own tolerance_mm (DisplayState).
  double current_target_radius_mm = 12.0;  // blue: a little larger than a 10 mm tolerance
  double cop_radius_mm = 7.0;              // green: smaller, so "on target" shows blue around it
  int min_radius_px = 4;                   // no circle shrinks below this on a small image
  int outline_thickness_px = 3;
};

// The layout that fits `base_of_support_mm` (>= 3 finite vertices with a nonzero extent in x
// and y) into `image_px` with `margin_px` free on every side. Throws std::invalid_argument
// naming the bad argument.
DisplayLayout fit_layout(const std::vector<Vec2>& base_of_support_mm, cv::Size image_px = {800, 800},
                         int margin_px = 60);

// The exact (sub-pixel) screen position of a design-frame point, by the formula above.
cv::Point2d to_pixel_exact(Vec2 mm, const DisplayLayout& layout);

// to_pixel_exact() rounded to the nearest pixel. Points far off the image saturate at
// +-kPixelLimit so that the conversion to int is always defined; non-finite input throws
// std::invalid_argument.
constexpr int kPixelLimit = 1'000'000;
cv::Point to_pixel(Vec2 mm, const DisplayLayout& layout);

// A length in mm as a radius in pixels, never below layout.min_radius_px.
int radius_px(double radius_mm, const DisplayLayout& layout);

}  // namespace stance::display
