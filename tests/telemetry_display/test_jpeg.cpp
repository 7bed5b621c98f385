#include <gtest/gtest.h>

#include <stdexcept>

#include "display_fixture.hpp"
#include "telemetry/display/jpeg.hpp"

namespace stance::display {
namespace {

using test::describe;
using test::is_colour;

TEST(Jpeg, RoundTripKeepsTheSizeAndTheColoursWhereTheyWere) {
  const DisplayState state = test::s1_standing_erect();
  const DisplayLayout layout = fit_layout(state.base_of_support_mm, {640, 480}, 40);
  const cv::Mat frame = render_display(state, layout);
  const std::vector<std::uint8_t> bytes = encode_jpeg(frame, 80);
  ASSERT_GT(bytes.size(), 2u);
  EXPECT_EQ(bytes[0], 0xFF);  // JPEG start-of-image marker
  EXPECT_EQ(bytes[1], 0xD8);
  const cv::Mat decoded = decode_jpeg(bytes);
  EXPECT_EQ(decoded.cols, 640);
  EXPECT_EQ(decoded.rows, 480);
  EXPECT_EQ(decoded.type(), CV_8UC3);
  constexpr int kTolerance = 40;  // lossy, but saturated primaries stay recognisable
  const auto check = [&](Vec2 mm, const cv::Scalar& colour) {
    const cv::Point at = to_pixel(mm, layout);
    EXPECT_TRUE(is_colour(decoded, at, colour, kTolerance)) << describe(decoded, at);
  };
  check(state.postures[1].target_mm, kPostureTarget);
  check(state.current_target_mm, kCurrentTarget);
  check(state.cop_mm, kCop);
  check({150, 120}, kBackground);
  // and the whole image is close on average
  EXPECT_LT(cv::norm(frame, decoded, cv::NORM_L1) / frame.total() / 3.0, 3.0);
}

TEST(Jpeg, QualityTradesSizeForFidelity) {
  const cv::Mat frame = render_display(test::s1_standing_erect(), cv::Size{640, 480});
  const auto low = encode_jpeg(frame, 10);
  const auto high = encode_jpeg(frame, 95);
  EXPECT_LT(low.size(), high.size());
  EXPECT_LT(cv::norm(frame, decode_jpeg(high), cv::NORM_L1),
            cv::norm(frame, decode_jpeg(low), cv::NORM_L1));
}

TEST(Jpeg, GreyImagesEncodeToo) {
  const cv::Mat grey(60, 80, CV_8UC1, cv::Scalar(128));
  const cv::Mat decoded = decode_jpeg(encode_jpeg(grey, 90));
  EXPECT_EQ(decoded.size(), grey.size());
  EXPECT_TRUE(is_colour(decoded, {40, 30}, {128, 128, 128}, 3));
}

TEST(Jpeg, BadInputIsRefused) {
  const cv::Mat frame(10, 10, CV_8UC3, kBackground);
  EXPECT_THROW(encode_jpeg(cv::Mat(), 80), std::invalid_argument);
  EXPECT_THROW(encode_jpeg(cv::Mat(10, 10, CV_32FC3), 80), std::invalid_argument);
  EXPECT_THROW(encode_jpeg(frame, 0), std::invalid_argument);
  EXPECT_THROW(encode_jpeg(frame, 101), std::invalid_argument);
  EXPECT_THROW(decode_jpeg({}), std::invalid_argument);
  EXPECT_THROW(decode_jpeg({0x01, 0x02, 0x03, 0x04}), std::invalid_argument);
}

}  // namespace
}  // namespace stance::display
