#include "app/recording_file.hpp"

#include <fmt/format.h>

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

// The recorder's columns that hold words, not numbers (app/recorder.cpp); every other column
// is a number column.
constexpr std::string_view kTextColumns[] = {"state", "action", "pull_dir", "active_flags",
                                             "controller"};

bool is_text_column(std::string_view name) {
  return std::find(std::begin(kTextColumns), std::end(kTextColumns), name) != std::end(kTextColumns);
}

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
