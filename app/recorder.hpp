#pragma once
// --record: one CSV row per control tick. Numbers are written in their shortest round-trip
// form so they read back exactly; flags are 0/1; `state` is spelled as in design.md. Rows
// are flushed as they are written so a crash loses at most the row being written.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "app/recording_file.hpp"
#include "app/tick_record.hpp"
#include "config/profile.hpp"

namespace stance::app {

class CsvRecorder {
 public:
  // Throws std::runtime_error naming the file if it cannot be opened.
  CsvRecorder(const std::filesystem::path& file, const config::Profile& profile);
  ~CsvRecorder();
  CsvRecorder(const CsvRecorder&) = delete;
  CsvRecorder& operator=(const CsvRecorder&) = delete;

  void write(const TickRecord& r);
  void close();  // flushes; throws if the data could not be written

  static std::vector<std::string> columns(const config::Profile& profile);

 private:
  std::filesystem::path path_;
  std::FILE* file_ = nullptr;
  std::string line_;
};

// Opens the CSV and, as soon as it is open, writes its sidecar (recording_file.hpp): a session
// that crashes still leaves both. If the sidecar cannot be written, the CSV is removed and the
// error is thrown: nothing is recorded without its sidecar.
std::unique_ptr<CsvRecorder> start_recording(const std::filesystem::path& file,
                                             const config::Profile& profile,
                                             const RecordingSidecar& sidecar);

// One row formatted exactly as the recorder writes it (without the newline).
std::string format_record_row(const TickRecord& r);

}  // namespace stance::app
