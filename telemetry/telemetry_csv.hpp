#pragma once
// stance-monitor --record: one CSV row per telemetry sample received, in arrival order.
// Columns are labelled with the profile's muscle names when the profile arrived before the
// first row (it is transient-local, so it normally does), else pw_<i> / amp_<i>.
#include <fstream>
#include <string>
#include <vector>

#include "telemetry/idl/Telemetry.h"

namespace stance::telemetry {

class TelemetryCsv {
 public:
  explicit TelemetryCsv(const std::string& path);  // throws std::runtime_error if unwritable
  void set_profile(const msg::Profile& profile);   // labels the per-channel columns
  void write(const msg::Telemetry& sample);
  void close();  // flushes; throws std::runtime_error on a write error
  std::size_t rows() const { return rows_; }

 private:
  void write_header(std::size_t channels);

  std::string path_;
  std::ofstream out_;
  std::vector<std::string> muscle_names_;
  bool header_written_ = false;
  std::size_t channels_ = 0;
  std::size_t rows_ = 0;
};

}  // namespace stance::telemetry
