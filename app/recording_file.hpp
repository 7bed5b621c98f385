#pragma once
// A `--record` CSV read back, with its sidecar SESSION.csv.json: the input of
// `stance-design identify` (and later of replay). Every number column is parsed exactly (the
// recorder writes shortest round-trip numbers); an empty cell is NaN. A truncated row, a cell
// that is not a number where one is expected or a missing sidecar is refused with
// RecordingError naming the file, line and column.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "config/profile.hpp"
#include "sim/subject.hpp"

namespace stance::app {

class RecordingError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// SESSION.csv.json, written beside every --record file when the recording starts.
struct RecordingSidecar {
  int format = 1;                       // of the sidecar and the CSV's columns
  std::string stance_version;           // PROJECT_VERSION of the binary that recorded
  std::optional<std::uint64_t> seed;    // the simulated subject's seed; none on hardware
  std::string command_line;             // argv joined with spaces
  std::string subject;                  // profile's subject name
  std::string identity_hash;            // config::identity_hash of the profile recorded with
  std::string drivers;                  // "sim" or "can"
  // "model": the simulated subject that ran ("two-plane" or "3d"); none (null) on hardware.
  // A sidecar written before the key existed has none: read as two-plane for "sim" (rung 1
  // was the only subject then), none for "can".
  std::optional<sim::SubjectModel> model;
  // "mjcf": for model 3d, the engine's model text (Subject::engine_model(), the MJCF generated
  // from the profile), so the run can be rebuilt; required then, absent otherwise.
  std::string mjcf;
};

std::filesystem::path sidecar_path(const std::filesystem::path& csv);  // csv + ".json"
// Writes the sidecar atomically (temporary file, rename). Throws std::runtime_error naming
// the file when it cannot be written, std::invalid_argument (writing nothing) when its
// model, drivers and mjcf disagree as read_sidecar would refuse.
void write_sidecar(const std::filesystem::path& csv, const RecordingSidecar& sidecar);
// Throws RecordingError naming the file and the key that is missing or wrong.
RecordingSidecar read_sidecar(const std::filesystem::path& csv);

class Recording {
 public:
  // Reads `csv` and its sidecar. Throws RecordingError.
  static Recording load(const std::filesystem::path& csv);

  const std::filesystem::path& file() const { return file_; }
  const RecordingSidecar& sidecar() const { return sidecar_; }
  const std::vector<std::string>& columns() const { return columns_; }
  std::size_t rows() const { return rows_; }
  bool has(std::string_view column) const;
  // A number column (t_s, cop_x_mm, walker_x_n, pw_r_gs, ...). Throws RecordingError
  // "<file>: no <column> column" when absent, or when the column holds text.
  const std::vector<double>& numbers(std::string_view column) const;
  // A text column (state, action, pull_dir, active_flags, controller). Throws like numbers().
  const std::vector<std::string>& text(std::string_view column) const;
  // SHA-256 of the CSV file's bytes, lower-case hex.
  const std::string& sha256() const { return sha256_; }

 private:
  std::filesystem::path file_;
  RecordingSidecar sidecar_;
  std::vector<std::string> columns_;
  std::size_t rows_ = 0;
  std::vector<std::vector<double>> numbers_;     // per column; empty for text columns
  std::vector<std::vector<std::string>> text_;   // per column; empty for number columns
  std::string sha256_;
};

}  // namespace stance::app
