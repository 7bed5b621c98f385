#include "telemetry/display/frame_writer.hpp"

#include <opencv2/imgcodecs.hpp>

#include <cstdio>
#include <stdexcept>
#include <system_error>

namespace stance::display {

PngFrameWriter::PngFrameWriter(std::filesystem::path directory)
    : directory_(std::move(directory)) {
  std::error_code ec;
  std::filesystem::create_directories(directory_, ec);
  if (ec || !std::filesystem::is_directory(directory_)) {
    throw std::runtime_error("cannot create the frame directory " + directory_.string() +
                             (ec ? ": " + ec.message() : ": it exists and is not a directory"));
  }
}

std::string PngFrameWriter::frame_name(std::size_t index) {
  char name[32];
  std::snprintf(name, sizeof name, "frame_%06zu.png", index);
  return name;
}

std::filesystem::path PngFrameWriter::write(const cv::Mat& frame) {
  const std::filesystem::path path = directory_ / frame_name(next_index_);
  bool written = false;
  try {
    written = !frame.empty() && cv::imwrite(path.string(), frame);
  } catch (const cv::Exception& e) {
    throw std::runtime_error("cannot write the frame " + path.string() + ": " + e.what());
  }
  if (!written) throw std::runtime_error("cannot write the frame " + path.string());
  ++next_index_;
  return path;
}

}  // namespace stance::display
