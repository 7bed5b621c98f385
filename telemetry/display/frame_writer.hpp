#pragma once
// Headless output of stance-display: numbered PNG frames in a directory that is created if it
// does not exist (frame_000000.png, frame_000001.png, ...), so a test or a video tool can read
// them in order.
#include <opencv2/core/mat.hpp>

#include <cstddef>
#include <filesystem>
#include <string>

namespace stance::display {

class PngFrameWriter {
 public:
  // Creates `directory` (and its parents). Throws std::runtime_error naming the path when it
  // cannot be created or exists and is not a directory.
  explicit PngFrameWriter(std::filesystem::path directory);

  // Writes the next frame; returns its path. Throws std::runtime_error naming the path if
  // the PNG cannot be written.
  std::filesystem::path write(const cv::Mat& frame);

  std::size_t frames_written() const { return next_index_; }
  const std::filesystem::path& directory() const { return directory_; }

  // The file name of frame `index`: frame_<index, 6 digits>.png.
  static std::string frame_name(std::size_t index);

 private:
  std::filesystem::path directory_;
  std::size_t next_index_ = 0;
};

}  // namespace stance::display
