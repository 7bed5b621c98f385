// Pixel checks of seed 001 Fig. 2c as rendered: every circle where to_pixel() says, in its
// colour, and white or black elsewhere.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "display_fixture.hpp"
#include "telemetry/display/render.hpp"

namespace stance::display {
namespace {

using test::count_colour;
using test::describe;
using test::is_colour;

struct Rendered {
  DisplayState state = test::s1_standing_erect();
  DisplayLayout layout = fit_layout(state.base_of_support_mm, {800, 800}, 60);
  cv::Mat draw() const { return render_display(state, layout); }
};

TEST(Render, ImageHasTheLayoutSizeAndIsBgr) {
  Rendered r;
  r.layout = fit_layout(r.state.base_of_support_mm, {640, 480}, 40);
  const cv::Mat image = r.draw();
  EXPECT_EQ(image.cols, 640);
  EXPECT_EQ(image.rows, 480);
  EXPECT_EQ(image.type(), CV_8UC3);
}

TEST(Render, YellowAtEachPostureTargetBlueAtTheCurrentGreenAtTheCop) {
  Rendered r;
  const cv::Mat image = r.draw();
  // erect is the current target, so blue covers its yellow circle.
  for (const char* name : {"forward", "forward-right", "forward-left"}) {
    for (const PostureTarget& p : r.state.postures) {
      if (p.name != name) continue;
      const cv::Point at = to_pixel(p.target_mm, r.layout);
      EXPECT_TRUE(is_colour(image, at, kPostureTarget)) << name << ": " << describe(image, at);
      // the whole tolerance disc is yellow: 8 mm off centre is still inside its 10 mm radius
      const cv::Point inside = to_pixel({p.target_mm.x + 8, p.target_mm.y}, r.layout);
      EXPECT_TRUE(is_colour(image, inside, kPostureTarget)) << name << ": "
                                                             << describe(image, inside);
    }
  }
  const cv::Point target = to_pixel(r.state.current_target_mm, r.layout);
  EXPECT_TRUE(is_colour(image, target, kCurrentTarget)) << describe(image, target);
  const cv::Point cop = to_pixel(r.state.cop_mm, r.layout);
  EXPECT_TRUE(is_colour(image, cop, kCop)) << describe(image, cop);
}

TEST(Render, WhiteBackgroundInsideAndOutsideTheOutlineAndBlackOnIt) {
  Rendered r;
  const cv::Mat image = r.draw();
  // inside the base of support, away from every circle
  for (Vec2 mm : {Vec2{150, 120}, Vec2{-40, -100}, Vec2{-40, 0}}) {
    const cv::Point at = to_pixel(mm, r.layout);
    EXPECT_TRUE(is_colour(image, at, kBackground)) << describe(image, at);
  }
  // in the margin, outside the outline (the state text is top-left, so check other corners)
  for (cv::Point at : {cv::Point(790, 10), cv::Point(10, 790), cv::Point(790, 790),
                       cv::Point(400, 795)}) {
    EXPECT_TRUE(is_colour(image, at, kBackground)) << describe(image, at);
  }
  // the black border, at the middle of each edge of the polygon
  const auto& bos = r.state.base_of_support_mm;
  for (std::size_t i = 0; i < bos.size(); ++i) {
    const Vec2 a = bos[i];
    const Vec2 b = bos[(i + 1) % bos.size()];
    const cv::Point mid = to_pixel({(a.x + b.x) / 2, (a.y + b.y) / 2}, r.layout);
    EXPECT_TRUE(is_colour(image, mid, kOutline, 40)) << "edge " << i << ": "
                                                     << describe(image, mid);
  }
}

TEST(Render, TheCopIsDrawnLastOnTopOfTheCurrentTarget) {
  Rendered r;
  r.state.cop_mm = r.state.current_target_mm;  // on target: green inside a blue ring
  const cv::Mat image = r.draw();
  const cv::Point centre = to_pixel(r.state.cop_mm, r.layout);
  EXPECT_TRUE(is_colour(image, centre, kCop)) << describe(image, centre);
  const double ring_mm = (r.layout.cop_radius_mm + r.layout.current_target_radius_mm) / 2.0;
  const cv::Point ring = to_pixel({r.state.cop_mm.x, r.state.cop_mm.y + ring_mm}, r.layout);
  EXPECT_TRUE(is_colour(image, ring, kCurrentTarget)) << describe(image, ring);
}

TEST(Render, TheBlueTargetLiesOverItsYellowPostureAndBothShowWhenApart) {
  Rendered r;
  r.state.current_target_mm = {40, -10};  // mid-ramp between postures
  const cv::Mat image = r.draw();
  for (const PostureTarget& p : r.state.postures) {
    const cv::Point at = to_pixel(p.target_mm, r.layout);
    EXPECT_TRUE(is_colour(image, at, kPostureTarget)) << p.name << ": " << describe(image, at);
  }
  const cv::Point target = to_pixel(r.state.current_target_mm, r.layout);
  EXPECT_TRUE(is_colour(image, target, kCurrentTarget)) << describe(image, target);
}

TEST(Render, MovingTheCopMovesTheGreenPixels) {
  Rendered r;
  const cv::Mat before = r.draw();
  const Vec2 old_cop = r.state.cop_mm;
  r.state.cop_mm = {120, -90};
  const cv::Mat after = r.draw();
  const cv::Point old_at = to_pixel(old_cop, r.layout);
  const cv::Point new_at = to_pixel(r.state.cop_mm, r.layout);
  EXPECT_TRUE(is_colour(before, old_at, kCop)) << describe(before, old_at);
  EXPECT_TRUE(is_colour(before, new_at, kBackground)) << describe(before, new_at);
  EXPECT_TRUE(is_colour(after, new_at, kCop)) << describe(after, new_at);
  EXPECT_TRUE(is_colour(after, old_at, kBackground)) << describe(after, old_at);
  // Same disc, moved: the number of green pixels does not change.
  EXPECT_EQ(count_colour(before, kCop), count_colour(after, kCop));
}

TEST(Render, AnInvalidCopDrawsNoGreen) {
  Rendered r;
  const int green_when_valid = count_colour(r.draw(), kCop);
  const double radius = r.layout.cop_radius_mm * r.layout.px_per_mm;
  EXPECT_NEAR(green_when_valid, M_PI * radius * radius, 0.25 * M_PI * radius * radius);
  r.state.cop_valid = false;
  r.state.cop_mm = {std::nan(""), std::nan("")};  // the usual marker; must not be drawn
  const cv::Mat image = r.draw();
  EXPECT_EQ(count_colour(image, kCop, 60), 0);
  // the rest of the display is still there
  EXPECT_TRUE(is_colour(image, to_pixel(r.state.current_target_mm, r.layout), kCurrentTarget));
}

TEST(Render, ACopOutsideTheBaseOfSupportButOnScreenIsDrawnWhereItIs) {
  Rendered r;
  r.state.cop_mm = {-100, 0};  // 36 mm behind the heels, still inside the image
  ASSERT_FALSE(inside_polygon(r.state.base_of_support_mm, r.state.cop_mm));
  const CopMarker marker = cop_marker(r.state.cop_mm, r.layout);
  EXPECT_FALSE(marker.clamped);
  EXPECT_EQ(marker.center_px, to_pixel(r.state.cop_mm, r.layout));
  const cv::Mat image = r.draw();
  EXPECT_TRUE(is_colour(image, marker.center_px, kCop)) << describe(image, marker.center_px);
  EXPECT_EQ(count_colour(image, kOffScreenIndicator, 60), 0);
}

TEST(Render, ACopOffTheImageIsClampedToTheNearestBorderAndRingedInRed) {
  Rendered r;
  r.state.cop_mm = {1000, 0};  // a metre anterior: off the top of the image
  const CopMarker marker = cop_marker(r.state.cop_mm, r.layout);
  EXPECT_TRUE(marker.clamped);
  const cv::Point exact = to_pixel(r.state.cop_mm, r.layout);
  EXPECT_LT(exact.y, 0);
  EXPECT_EQ(marker.center_px.x, exact.x);  // same column: the subject sees the direction
  EXPECT_GE(marker.center_px.y - marker.radius_px, 0);
  EXPECT_LT(marker.center_px.y, 40);  // at the top border
  const cv::Mat image = r.draw();
  EXPECT_TRUE(is_colour(image, marker.center_px, kCop)) << describe(image, marker.center_px);
  EXPECT_GT(count_colour(image, kOffScreenIndicator, 60), 50);
  // the red ring sits just outside the green disc
  const cv::Point ring{marker.center_px.x + marker.radius_px + 4, marker.center_px.y};
  EXPECT_TRUE(is_colour(image, ring, kOffScreenIndicator, 60)) << describe(image, ring);

  // Behind and to the left, far away: the bottom-left corner.
  r.state.cop_mm = {-5000, 5000};
  const CopMarker corner = cop_marker(r.state.cop_mm, r.layout);
  EXPECT_TRUE(corner.clamped);
  EXPECT_LT(corner.center_px.x, 40);
  EXPECT_GT(corner.center_px.y, 760);
  EXPECT_LE(corner.center_px.y + corner.radius_px, 799);
  EXPECT_TRUE(is_colour(r.draw(), corner.center_px, kCop));
}

TEST(Render, StateTextGoesInTheTopLeftCorner) {
  Rendered r;
  const cv::Rect corner(0, 0, 200, 40);
  const cv::Mat with_text = r.draw()(corner);
  EXPECT_GT(count_colour(with_text, kStateText, 30), 20);
  r.state.state.clear();
  EXPECT_EQ(count_colour(r.draw()(corner), kBackground), corner.area());
}

TEST(Render, ABadStateIsRefusedNamingTheField) {
  Rendered r;
  r.state.postures[2].tolerance_mm = -1;
  try {
    r.draw();
    FAIL() << "expected an error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("postures[2] (forward-right).tolerance_mm"),
              std::string::npos)
        << e.what();
  }
  Rendered nan_cop;
  nan_cop.state.cop_mm = {std::nan(""), 0};
  EXPECT_THROW(nan_cop.draw(), std::invalid_argument);
  Rendered no_bos;
  no_bos.state.base_of_support_mm.resize(2);
  EXPECT_THROW(render_display(no_bos.state), std::invalid_argument);
}

TEST(Render, TheFittingOverloadMatchesAnExplicitFit) {
  Rendered r;
  const cv::Mat fitted = render_display(r.state, cv::Size{800, 800});
  EXPECT_EQ(cv::norm(fitted, r.draw(), cv::NORM_INF), 0.0);
}

}  // namespace
}  // namespace stance::display
