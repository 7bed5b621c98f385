#pragma once
// JPEG bytes of a rendered display frame, for the low-rate JPEG frame topic that serves
// viewers without the renderer (issue 5). Separate from render.hpp so that a publisher can
// encode without drawing and a test can check the round trip.
#include <opencv2/core/mat.hpp>

#include <cstdint>
#include <vector>

namespace stance::display {

// Baseline JPEG of a CV_8UC3 (BGR) or CV_8UC1 image. quality is libjpeg's 1..100 (higher:
// larger and closer to the original). Throws std::invalid_argument for an empty image, another
// pixel type or a quality outside 1..100, and std::runtime_error if the encoder fails.
std::vector<std::uint8_t> encode_jpeg(const cv::Mat& image, int quality = 80);

// The image back from JPEG bytes (CV_8UC3 BGR). Throws std::invalid_argument if the bytes are
// not a decodable image.
cv::Mat decode_jpeg(const std::vector<std::uint8_t>& bytes);

}  // namespace stance::display
