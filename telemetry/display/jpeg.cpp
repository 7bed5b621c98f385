#include "telemetry/display/jpeg.hpp"

#include <opencv2/imgcodecs.hpp>

#include <stdexcept>
#include <string>

namespace stance::display {

std::vector<std::uint8_t> encode_jpeg(const cv::Mat& image, int quality) {
  if (image.empty()) throw std::invalid_argument("encode_jpeg: the image is empty");
  if (image.type() != CV_8UC3 && image.type() != CV_8UC1) {
    throw std::invalid_argument("encode_jpeg: pixel type " + std::to_string(image.type()) +
                                " is neither CV_8UC3 (BGR) nor CV_8UC1 (grey)");
  }
  if (quality < 1 || quality > 100) {
    throw std::invalid_argument("encode_jpeg: quality = " + std::to_string(quality) +
                                ": must be in 1..100");
  }
  std::vector<std::uint8_t> bytes;
  if (!cv::imencode(".jpg", image, bytes, {cv::IMWRITE_JPEG_QUALITY, quality})) {
    throw std::runtime_error("encode_jpeg: the JPEG encoder failed");
  }
  return bytes;
}

cv::Mat decode_jpeg(const std::vector<std::uint8_t>& bytes) {
  if (bytes.empty()) throw std::invalid_argument("decode_jpeg: no bytes");
  cv::Mat image = cv::imdecode(bytes, cv::IMREAD_COLOR);
  if (image.empty()) {
    throw std::invalid_argument("decode_jpeg: " + std::to_string(bytes.size()) +
                                " bytes are not a decodable image");
  }
  return image;
}

}  // namespace stance::display
