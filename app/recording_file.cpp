#include "app/recording_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstring>
#include <fstream>
#include <limits>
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

Recording Recording::load(const std::filesystem::path& csv) {
  Recording r;
  r.file_ = csv;
  const std::string bytes = read_file(csv, "the recording");
  const std::string name = csv.string();
  r.sidecar_ = read_sidecar(csv);
  r.sha256_ = sha256_hex(bytes);

  const char* const begin = bytes.data();
  const char* const end = begin + bytes.size();
  if (begin == end) throw RecordingError(name + ": empty file (no header line, no rows)");

  // The line [line_begin, line_end), without its '\n' (and a '\r' before it, if any).
  const char* line_begin = begin;
  const char* line_end = nullptr;
  bool line_terminated = false;
  const auto find_line_end = [&] {
    const void* nl = std::memchr(line_begin, '\n', static_cast<std::size_t>(end - line_begin));
    line_terminated = nl != nullptr;
    line_end = line_terminated ? static_cast<const char*>(nl) : end;
  };
  const auto content_end = [&] {
    return (line_end > line_begin && line_end[-1] == '\r') ? line_end - 1 : line_end;
  };

  find_line_end();
  {
    const char* cell = line_begin;
    const char* stop = content_end();
    while (true) {
      const char* comma = std::find(cell, stop, ',');
      r.columns_.emplace_back(cell, comma);
      if (comma == stop) break;
      cell = comma + 1;
    }
  }
  for (std::size_t c = 0; c < r.columns_.size(); ++c) {
    if (r.columns_[c].empty()) {
      throw RecordingError(fmt::format("{}:1: column {} has no name", name, c + 1));
    }
    for (std::size_t d = 0; d < c; ++d) {
      if (r.columns_[d] == r.columns_[c]) {
        throw RecordingError(fmt::format("{}:1: column {} appears twice (columns {} and {})", name,
                                         r.columns_[c], d + 1, c + 1));
      }
    }
  }
  const std::size_t n = r.columns_.size();
  std::vector<bool> text(n);
  for (std::size_t c = 0; c < n; ++c) text[c] = is_text_column(r.columns_[c]);

  line_begin = line_terminated ? line_end + 1 : end;
  if (line_begin == end) throw RecordingError(name + ": header only, no rows");

  const std::size_t expected_rows =
      static_cast<std::size_t>(std::count(line_begin, end, '\n')) + 1;
  r.numbers_.resize(n);
  r.text_.resize(n);
  for (std::size_t c = 0; c < n; ++c) {
    if (text[c]) {
      r.text_[c].reserve(expected_rows);
    } else {
      r.numbers_[c].reserve(expected_rows);
    }
  }

  std::size_t line_number = 1;
  while (line_begin < end) {
    ++line_number;
    find_line_end();
    const char* stop = content_end();
    const std::size_t cells = static_cast<std::size_t>(std::count(line_begin, stop, ',')) + 1;
    if (cells != n) {
      throw RecordingError(fmt::format("{}:{}: expected {} cells, found {}{}", name, line_number, n,
                                       cells,
                                       line_terminated ? "" : " (the last row is cut off)"));
    }
    if (!line_terminated) {
      // The recorder ends every row with a line break: without one the row was being written
      // when the session stopped, and its last number may be cut short.
      throw RecordingError(fmt::format(
          "{}:{}: the last row has no line break: it was cut off while being written", name,
          line_number));
    }
    const char* cell = line_begin;
    for (std::size_t c = 0; c < n; ++c) {
      const char* comma = c + 1 < n ? static_cast<const char*>(std::memchr(cell, ',', static_cast<std::size_t>(stop - cell)))
                                    : stop;
      if (text[c]) {
        r.text_[c].emplace_back(cell, comma);
      } else if (cell == comma) {
        r.numbers_[c].push_back(std::numeric_limits<double>::quiet_NaN());
      } else {
        double v = 0.0;
        const std::from_chars_result parsed = std::from_chars(cell, comma, v);
        if (parsed.ec != std::errc{} || parsed.ptr != comma) {
          throw RecordingError(fmt::format("{}:{}: column {} ({}): \"{}\" is not a number", name,
                                           line_number, r.columns_[c], c + 1,
                                           std::string_view(cell, static_cast<std::size_t>(comma - cell))));
        }
        r.numbers_[c].push_back(v);
      }
      cell = comma + 1;
    }
    ++r.rows_;
    line_begin = line_end + 1;
  }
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
