#include "app/recording_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <memory>
#include <system_error>

#include "core/sha256.hpp"

namespace stance::app {

namespace {

using nlohmann::json;

constexpr int kSidecarFormat = 1;

// The recorder's columns that hold words, not numbers (app/recorder.cpp); every other column
// is a number column.
constexpr std::string_view kTextColumns[] = {"state", "action", "pull_dir", "active_flags"};

bool is_text_column(std::string_view name) {
  return std::find(std::begin(kTextColumns), std::end(kTextColumns), name) != std::end(kTextColumns);
}

// Writes `text` to `path` through a temporary file beside it: a reader (or a session that
// crashes right after) sees the whole file or none, never half of one.
void write_file_atomically(const std::filesystem::path& path, const std::string& text) {
  std::filesystem::path temporary = path;
  temporary += ".tmp";
  const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) {
    throw std::runtime_error(fmt::format("cannot write recording sidecar '{}': {}", path.string(),
                                         std::strerror(errno)));
  }
  std::size_t written = 0;
  int error = 0;
  while (written < text.size()) {
    const ssize_t n = ::write(fd, text.data() + written, text.size() - written);
    if (n < 0) {
      if (errno == EINTR) continue;
      error = errno;
      break;
    }
    written += static_cast<std::size_t>(n);
  }
  // fsync: the sidecar describes a session that may end in a power cut; it must be on disk
  // before the rename makes it visible.
  if (error == 0 && ::fsync(fd) != 0) error = errno;
  if (::close(fd) != 0 && error == 0) error = errno;
  if (error == 0 && std::rename(temporary.c_str(), path.c_str()) != 0) error = errno;
  if (error != 0) {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    throw std::runtime_error(fmt::format("cannot write recording sidecar '{}': {}", path.string(),
                                         std::strerror(error)));
  }
}

std::string read_file(const std::filesystem::path& path, const char* what) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw RecordingError(fmt::format("{}: cannot open {}: {}", path.string(), what,
                                     std::strerror(errno)));
  }
  std::string bytes;
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  in.seekg(0, std::ios::beg);
  if (size > 0) {
    bytes.resize(static_cast<std::size_t>(size));
    in.read(bytes.data(), size);
  }
  if (!in) throw RecordingError(fmt::format("{}: cannot read {}", path.string(), what));
  return bytes;
}

const json& required_key(const json& doc, const std::filesystem::path& file, const char* key) {
  const auto it = doc.find(key);
  if (it == doc.end()) {
    throw RecordingError(fmt::format("{}: no \"{}\" key", file.string(), key));
  }
  return *it;
}

std::string required_string(const json& doc, const std::filesystem::path& file, const char* key) {
  const json& v = required_key(doc, file, key);
  if (!v.is_string()) {
    throw RecordingError(fmt::format("{}: \"{}\" must be a string, not {}", file.string(), key,
                                     v.dump()));
  }
  return v.get<std::string>();
}

bool is_lower_hex_sha256(const std::string& s) {
  return s.size() == 64 && std::all_of(s.begin(), s.end(), [](char c) {
           return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f');
         });
}

}  // namespace

std::filesystem::path sidecar_path(const std::filesystem::path& csv) {
  std::filesystem::path p = csv;
  p += ".json";
  return p;
}

void write_sidecar(const std::filesystem::path& csv, const RecordingSidecar& sidecar) {
  json doc;
  doc["format"] = sidecar.format;
  doc["stance_version"] = sidecar.stance_version;
  doc["seed"] = sidecar.seed ? json(*sidecar.seed) : json(nullptr);
  doc["command_line"] = sidecar.command_line;
  doc["subject"] = sidecar.subject;
  doc["identity_hash"] = sidecar.identity_hash;
  doc["drivers"] = sidecar.drivers;
  write_file_atomically(sidecar_path(csv), doc.dump(2) + "\n");
}

RecordingSidecar read_sidecar(const std::filesystem::path& csv) {
  const std::filesystem::path file = sidecar_path(csv);
  if (!std::filesystem::exists(file)) {
    throw RecordingError(fmt::format(
        "{}: no sidecar {} (every --record writes one when the recording starts; without it "
        "the recording's subject and seed are unknown)",
        csv.string(), file.string()));
  }
  const std::string text = read_file(file, "the recording sidecar");
  json doc;
  try {
    doc = json::parse(text);
  } catch (const json::parse_error& e) {
    throw RecordingError(fmt::format("{}: not valid JSON: {}", file.string(), e.what()));
  }
  if (!doc.is_object()) {
    throw RecordingError(fmt::format("{}: must be a JSON object", file.string()));
  }

  RecordingSidecar s;
  const json& format = required_key(doc, file, "format");
  if (!format.is_number_integer()) {
    throw RecordingError(fmt::format("{}: \"format\" must be an integer, not {}", file.string(),
                                     format.dump()));
  }
  if (format.get<long long>() != kSidecarFormat) {
    throw RecordingError(fmt::format("{}: \"format\" is {}; this stance reads format {} only",
                                     file.string(), format.dump(), kSidecarFormat));
  }
  s.format = kSidecarFormat;
  s.stance_version = required_string(doc, file, "stance_version");
  const json& seed = required_key(doc, file, "seed");
  if (seed.is_number_unsigned()) {
    s.seed = seed.get<std::uint64_t>();
  } else if (!seed.is_null()) {
    throw RecordingError(fmt::format(
        "{}: \"seed\" must be a non-negative integer or null (hardware), not {}", file.string(),
        seed.dump()));
  }
  s.command_line = required_string(doc, file, "command_line");
  s.subject = required_string(doc, file, "subject");
  s.identity_hash = required_string(doc, file, "identity_hash");
  if (!is_lower_hex_sha256(s.identity_hash)) {
    throw RecordingError(fmt::format(
        "{}: \"identity_hash\" must be 64 lower-case hex digits (SHA-256), not \"{}\"",
        file.string(), s.identity_hash));
  }
  s.drivers = required_string(doc, file, "drivers");
  if (s.drivers != "sim" && s.drivers != "can") {
    throw RecordingError(fmt::format("{}: \"drivers\" must be \"sim\" or \"can\", not \"{}\"",
                                     file.string(), s.drivers));
  }
  return s;
}

namespace {

// The CSV's cells as they are parsed, line by line, from blocks of the file: the whole file is
// never held in memory (a 30-minute session is ~50 MB), and nothing but the text columns'
// cells allocates per cell.
class CsvParser {
 public:
  explicit CsvParser(std::string name) : name_(std::move(name)) {}

  // One line without its '\n' (a '\r' before it is dropped); `terminated`: it had a '\n'.
  void line(const char* begin, const char* end, bool terminated) {
    ++line_number_;
    if (end > begin && end[-1] == '\r') --end;
    if (line_number_ == 1) {
      header(begin, end);
    } else {
      row(begin, end, terminated);
    }
  }

  // Room for the rows a file of `file_bytes` holds if they are as long as those seen so far.
  void reserve_for(std::uintmax_t file_bytes) {
    if (rows_ == 0 || row_bytes_ == 0) return;
    const double per_row = static_cast<double>(row_bytes_) / static_cast<double>(rows_);
    const auto rows = static_cast<std::size_t>(static_cast<double>(file_bytes) / per_row * 1.05) + 16;
    for (std::size_t c = 0; c < columns_.size(); ++c) {
      if (text_column_[c]) {
        text_[c].reserve(rows);
      } else {
        numbers_[c].reserve(rows);
      }
    }
  }

  // Throws for an empty file or a header without rows.
  void finish() const {
    if (line_number_ == 0) throw RecordingError(name_ + ": empty file (no header line, no rows)");
    if (rows_ == 0) throw RecordingError(name_ + ": header only, no rows");
  }

  std::vector<std::string> columns_;
  std::vector<bool> text_column_;
  std::vector<std::vector<double>> numbers_;
  std::vector<std::vector<std::string>> text_;
  std::size_t rows_ = 0;

 private:
  void header(const char* begin, const char* end) {
    const char* cell = begin;
    while (true) {
      const char* comma = std::find(cell, end, ',');
      columns_.emplace_back(cell, comma);
      if (comma == end) break;
      cell = comma + 1;
    }
    for (std::size_t c = 0; c < columns_.size(); ++c) {
      if (columns_[c].empty()) {
        throw RecordingError(fmt::format("{}:1: column {} has no name", name_, c + 1));
      }
      for (std::size_t d = 0; d < c; ++d) {
        if (columns_[d] == columns_[c]) {
          throw RecordingError(fmt::format("{}:1: column {} appears twice (columns {} and {})",
                                           name_, columns_[c], d + 1, c + 1));
        }
      }
    }
    const std::size_t n = columns_.size();
    text_column_.resize(n);
    for (std::size_t c = 0; c < n; ++c) text_column_[c] = is_text_column(columns_[c]);
    numbers_.resize(n);
    text_.resize(n);
  }

  void row(const char* begin, const char* end, bool terminated) {
    const std::size_t n = columns_.size();
    if (!terminated) {
      // The recorder ends every row with a line break: without one the row was being written
      // when the session stopped, and its last number may be cut short.
      const std::size_t cells = count_cells(begin, end);
      if (cells != n) throw wrong_cell_count(cells, " (the last row is cut off)");
      throw RecordingError(fmt::format(
          "{}:{}: the last row has no line break: it was cut off while being written", name_,
          line_number_));
    }
    const char* cell = begin;
    for (std::size_t c = 0; c < n; ++c) {
      const char* stop =
          static_cast<const char*>(std::memchr(cell, ',', static_cast<std::size_t>(end - cell)));
      const bool last = c + 1 == n;
      if (last != (stop == nullptr)) throw wrong_cell_count(count_cells(begin, end), "");
      if (last) stop = end;
      if (text_column_[c]) {
        text_[c].emplace_back(cell, stop);
      } else if (cell == stop) {
        numbers_[c].push_back(std::numeric_limits<double>::quiet_NaN());
      } else {
        double v = 0.0;
        const std::from_chars_result parsed = std::from_chars(cell, stop, v);
        if (parsed.ec != std::errc{} || parsed.ptr != stop) {
          throw RecordingError(fmt::format(
              "{}:{}: column {} ({}): \"{}\" is not a number", name_, line_number_, columns_[c],
              c + 1, std::string_view(cell, static_cast<std::size_t>(stop - cell))));
        }
        numbers_[c].push_back(v);
      }
      cell = stop + 1;
    }
    ++rows_;
    row_bytes_ += static_cast<std::size_t>(end - begin) + 1;
  }

  static std::size_t count_cells(const char* begin, const char* end) {
    return static_cast<std::size_t>(std::count(begin, end, ',')) + 1;
  }

  RecordingError wrong_cell_count(std::size_t cells, const char* note) const {
    return RecordingError(fmt::format("{}:{}: expected {} cells, found {}{}", name_, line_number_,
                                      columns_.size(), cells, note));
  }

  std::string name_;
  std::size_t line_number_ = 0;
  std::size_t row_bytes_ = 0;
};

}  // namespace

Recording Recording::load(const std::filesystem::path& csv) {
  const std::string name = csv.string();
  std::FILE* file = std::fopen(csv.c_str(), "rb");
  if (file == nullptr) {
    throw RecordingError(fmt::format("{}: cannot open the recording: {}", name, std::strerror(errno)));
  }
  const std::unique_ptr<std::FILE, int (*)(std::FILE*)> closer(file, &std::fclose);
  Recording r;
  r.file_ = csv;
  r.sidecar_ = read_sidecar(csv);

  std::error_code size_error;
  const std::uintmax_t file_bytes = std::filesystem::file_size(csv, size_error);
  CsvParser parser(name);
  Sha256 sha;
  // Blocks of the file; a line cut by a block's end is moved to the front and completed by
  // the next read.
  std::vector<char> buffer(std::size_t{1} << 20);
  std::size_t carried = 0;
  bool reserved = false;
  while (true) {
    if (carried == buffer.size()) buffer.resize(buffer.size() * 2);  // a line longer than a block
    const std::size_t got = std::fread(buffer.data() + carried, 1, buffer.size() - carried, file);
    if (got == 0) {
      if (std::ferror(file) != 0) throw RecordingError(name + ": cannot read the recording");
      if (carried > 0) parser.line(buffer.data(), buffer.data() + carried, false);
      break;
    }
    sha.update(std::string_view(buffer.data() + carried, got));
    const char* const filled = buffer.data() + carried + got;
    const char* line = buffer.data();
    while (const void* nl = std::memchr(line, '\n', static_cast<std::size_t>(filled - line))) {
      const char* line_end = static_cast<const char*>(nl);
      parser.line(line, line_end, true);
      line = line_end + 1;
    }
    if (!reserved && !size_error) {
      parser.reserve_for(file_bytes);
      reserved = parser.rows_ > 0;
    }
    carried = static_cast<std::size_t>(filled - line);
    std::memmove(buffer.data(), line, carried);
  }
  parser.finish();
  r.sha256_ = sha.hex();
  r.columns_ = std::move(parser.columns_);
  r.rows_ = parser.rows_;
  r.numbers_ = std::move(parser.numbers_);
  r.text_ = std::move(parser.text_);
  return r;
}

bool Recording::has(std::string_view column) const {
  return std::find(columns_.begin(), columns_.end(), column) != columns_.end();
}

namespace {
std::size_t column_index(const std::vector<std::string>& columns, std::string_view column,
                         const std::filesystem::path& file) {
  const auto it = std::find(columns.begin(), columns.end(), column);
  if (it == columns.end()) {
    throw RecordingError(fmt::format("{}: no {} column", file.string(), column));
  }
  return static_cast<std::size_t>(it - columns.begin());
}
}  // namespace

const std::vector<double>& Recording::numbers(std::string_view column) const {
  const std::size_t c = column_index(columns_, column, file_);
  if (is_text_column(columns_[c])) {
    throw RecordingError(fmt::format("{}: column {} holds text, not numbers", file_.string(), column));
  }
  return numbers_[c];
}

const std::vector<std::string>& Recording::text(std::string_view column) const {
  const std::size_t c = column_index(columns_, column, file_);
  if (!is_text_column(columns_[c])) {
    throw RecordingError(fmt::format("{}: column {} holds numbers, not text", file_.string(), column));
  }
  return text_[c];
}

}  // namespace stance::app
