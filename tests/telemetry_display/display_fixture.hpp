#pragma once
// Shared test data: S1's base of support and posture targets (config/subjects/S1.toml) and
// pixel helpers for checking what render_display() drew where.
#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "telemetry/display/display_state.hpp"
#include "telemetry/display/render.hpp"

namespace stance::display::test {

inline DisplayState s1_standing_erect() {
  DisplayState s;
  s.base_of_support_mm = {{-64, 156}, {191, 156}, {191, -156}, {-64, -156}};
  s.postures = {{"erect", {20, 0}, 10},
                {"forward", {70, 0}, 10},
                {"forward-right", {60, -30}, 10},
                {"forward-left", {60, 30}, 10}};
  s.current_target_mm = {20, 0};
  s.cop_valid = true;
  s.cop_mm = {0, 80};  // well away from every target, inside the base of support
  s.state = "stand";
  return s;
}

inline cv::Vec3b pixel(const cv::Mat& image, cv::Point p) { return image.at<cv::Vec3b>(p); }

// True when the pixel is within `tolerance` of `colour` in every channel (BGR).
inline bool is_colour(const cv::Mat& image, cv::Point p, const cv::Scalar& colour,
                      int tolerance = 0) {
  const cv::Vec3b px = pixel(image, p);
  for (int c = 0; c < 3; ++c) {
    if (std::abs(int{px[c]} - static_cast<int>(colour[c])) > tolerance) return false;
  }
  return true;
}

inline int count_colour(const cv::Mat& image, const cv::Scalar& colour, int tolerance = 0) {
  int n = 0;
  for (int y = 0; y < image.rows; ++y) {
    for (int x = 0; x < image.cols; ++x) n += is_colour(image, {x, y}, colour, tolerance);
  }
  return n;
}

inline std::string describe(const cv::Mat& image, cv::Point p) {
  const cv::Vec3b px = pixel(image, p);
  return "pixel (" + std::to_string(p.x) + ", " + std::to_string(p.y) + ") is BGR " +
         std::to_string(px[0]) + "," + std::to_string(px[1]) + "," + std::to_string(px[2]);
}

// A fresh, empty directory under the temp dir, removed when the object goes.
class TempDir {
 public:
  explicit TempDir(const std::string& tag)
      : path_(std::filesystem::temp_directory_path() /
              ("stance_display_" + tag + "_" + std::to_string(::getpid()))) {
    std::filesystem::remove_all(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

}  // namespace stance::display::test
