#pragma once
// The subject's CoP target display of seed 001 Fig. 2c, drawn into an image: "CoP end-points
// within the BoS (black border). The yellow circles represent the optimal target locations ...
// The blue circle represents the current choice for the subject to lean ... The green circle
// traces the current exact location of the subject's CoP" (seed 001 §2.6.1 and Fig. 2 caption).
// Pure: no window, no files, no clock; the same state and layout give the same pixels.
#include <opencv2/core/mat.hpp>

#include "telemetry/display/display_state.hpp"
#include "telemetry/display/layout.hpp"

namespace stance::display {

// Colours, OpenCV BGR order. Saturated primaries so that tests (and JPEG viewers) can tell
// them apart with a wide tolerance.
inline const cv::Scalar kBackground{255, 255, 255};     // white
inline const cv::Scalar kOutline{0, 0, 0};              // black border of the BoS
inline const cv::Scalar kPostureTarget{0, 255, 255};    // yellow
inline const cv::Scalar kCurrentTarget{255, 0, 0};      // blue
inline const cv::Scalar kCop{0, 255, 0};                // green
inline const cv::Scalar kOffScreenIndicator{0, 0, 255}; // red ring round a clamped CoP
inline const cv::Scalar kStateText{96, 96, 96};         // grey, top-left corner

// Where the green circle goes. A CoP whose circle would not fit entirely inside the image
// (the subject is far outside the base of support, or the plates report a wild value) is
// clamped to the nearest position where it fits, on the image border, and `clamped` is set:
// the renderer then rings it in red, so the subject still sees which way they are off. A CoP
// outside the base of support but on the image is drawn where it is (outside the outline).
struct CopMarker {
  cv::Point center_px;
  int radius_px = 0;
  bool clamped = false;
};
CopMarker cop_marker(Vec2 cop_mm, const DisplayLayout& layout);

// Draws, in this order: white background, the base-of-support outline, a yellow circle per
// posture target (radius = its tolerance), the blue current target, the green CoP when
// cop_valid (last, on top of everything), and the state name in the top-left corner.
// Returns a CV_8UC3 BGR image of layout.image_px. Throws std::invalid_argument with
// validate()'s message when the state cannot be drawn.
cv::Mat render_display(const DisplayState& state, const DisplayLayout& layout);

// render_display() with fit_layout(state.base_of_support_mm, image_px): the layout follows the
// base of support of each state, so a new profile re-fits the screen.
cv::Mat render_display(const DisplayState& state, cv::Size image_px = {800, 800});

}  // namespace stance::display
