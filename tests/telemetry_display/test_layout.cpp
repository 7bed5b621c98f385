#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "display_fixture.hpp"
#include "telemetry/display/layout.hpp"

namespace stance::display {
namespace {

TEST(Layout, ToPixelFollowsTheDocumentedFormula) {
  DisplayLayout layout;
  layout.image_px = {400, 300};
  layout.center_mm = {0, 0};
  layout.px_per_mm = 2.0;
  // screen_x = 200 - y * 2, screen_y = 150 - x * 2
  EXPECT_EQ(to_pixel({10, 20}, layout), cv::Point(160, 130));
  EXPECT_EQ(to_pixel({-10, -20}, layout), cv::Point(240, 170));
  layout.center_mm = {5, -5};
  EXPECT_EQ(to_pixel({5, -5}, layout), cv::Point(200, 150));
  EXPECT_EQ(to_pixel({15, -5}, layout), cv::Point(200, 130));  // 10 mm anterior: 20 px up
  EXPECT_EQ(to_pixel({5, 5}, layout), cv::Point(180, 150));    // 10 mm left: 20 px left
}

TEST(Layout, AnteriorIsUpAndLeftIsLeft) {
  const DisplayLayout layout = fit_layout(test::s1_standing_erect().base_of_support_mm);
  const cv::Point origin = to_pixel({0, 0}, layout);
  const cv::Point forward = to_pixel({50, 0}, layout);
  const cv::Point left = to_pixel({0, 50}, layout);
  EXPECT_LT(forward.y, origin.y);
  EXPECT_EQ(forward.x, origin.x);
  EXPECT_LT(left.x, origin.x);
  EXPECT_EQ(left.y, origin.y);
}

TEST(Layout, FitCentresTheBaseOfSupportAndTouchesTheMarginOnItsLongerSide) {
  // S1: x from -64 to 191 (255 mm, vertical), y from -156 to 156 (312 mm, horizontal).
  const DisplayLayout layout = fit_layout(test::s1_standing_erect().base_of_support_mm,
                                          {800, 800}, 60);
  EXPECT_DOUBLE_EQ(layout.px_per_mm, 680.0 / 312.0);
  EXPECT_DOUBLE_EQ(layout.center_mm.x, 63.5);
  EXPECT_DOUBLE_EQ(layout.center_mm.y, 0.0);
  EXPECT_EQ(to_pixel({63.5, 0}, layout), cv::Point(400, 400));
  EXPECT_EQ(to_pixel({63.5, 156}, layout).x, 60);   // left edge of the feet at the margin
  EXPECT_EQ(to_pixel({63.5, -156}, layout).x, 740);
  const int toes_y = to_pixel({191, 0}, layout).y;
  const int heels_y = to_pixel({-64, 0}, layout).y;
  EXPECT_GT(toes_y, 60);  // the shorter side stays inside the margin
  EXPECT_LT(heels_y, 740);
  EXPECT_EQ(toes_y + heels_y, 800);
}

TEST(Layout, FitOnAWideImageIsLimitedByHeight) {
  const DisplayLayout layout = fit_layout({{0, 0}, {100, 0}, {100, 100}, {0, 100}}, {1000, 400}, 50);
  EXPECT_DOUBLE_EQ(layout.px_per_mm, 3.0);  // (400 - 100) / 100, not (1000 - 100) / 100
  EXPECT_EQ(to_pixel({100, 50}, layout), cv::Point(500, 50));
  EXPECT_EQ(to_pixel({0, 50}, layout), cv::Point(500, 350));
}

TEST(Layout, FitRejectsWhatCannotBeFitted) {
  EXPECT_THROW(fit_layout({{0, 0}, {1, 1}}), std::invalid_argument);
  EXPECT_THROW(fit_layout({{0, 0}, {10, 0}, {20, 0}}), std::invalid_argument);  // a line
  EXPECT_THROW(fit_layout({{0, 0}, {10, 0}, {std::nan(""), 5}}), std::invalid_argument);
  EXPECT_THROW(fit_layout({{0, 0}, {10, 0}, {10, 10}}, {100, 100}, 50), std::invalid_argument);
  EXPECT_THROW(fit_layout({{0, 0}, {10, 0}, {10, 10}}, {100, 100}, -1), std::invalid_argument);
  try {
    fit_layout({{0, 0}, {1, 1}});
    FAIL() << "expected an error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("base_of_support_mm has 2 vertices"), std::string::npos)
        << e.what();
  }
}

TEST(Layout, ToPixelSaturatesFarPointsAndRejectsNonFinite) {
  const DisplayLayout layout = fit_layout(test::s1_standing_erect().base_of_support_mm);
  EXPECT_EQ(to_pixel({1e300, -1e300}, layout), cv::Point(kPixelLimit, -kPixelLimit));
  EXPECT_THROW(to_pixel({std::nan(""), 0}, layout), std::invalid_argument);
  EXPECT_THROW(to_pixel({0, INFINITY}, layout), std::invalid_argument);
}

TEST(Layout, RadiusScalesWithTheLayoutButNeverVanishes) {
  DisplayLayout layout;
  layout.px_per_mm = 2.5;
  EXPECT_EQ(radius_px(10.0, layout), 25);
  layout.px_per_mm = 0.01;
  EXPECT_EQ(radius_px(10.0, layout), layout.min_radius_px);
}

}  // namespace
}  // namespace stance::display
