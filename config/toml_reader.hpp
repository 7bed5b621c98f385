#pragma once
// Internal to config/: typed, path-aware reading of toml++ tables. Every read either returns
// a value or records a ConfigProblem (file, dotted key, value as written, rule), so a loader
// walks the whole file and reports every problem in one pass. Not part of the public API:
// nothing outside config/ includes this (the pure core never sees TOML).
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <toml++/toml.h>

#include "config/load.hpp"

namespace stance::config::detail {

inline constexpr const char* kMissing = "(missing)";

// The problems found in one file; thrown as one ConfigError at the end of a load.
class Problems {
 public:
  explicit Problems(std::string file) : file_(std::move(file)) {}
  void add(std::string key, std::string value, std::string rule);
  bool empty() const { return problems_.empty(); }
  const std::string& file() const { return file_; }
  void throw_if_any();  // throws ConfigError with everything collected

 private:
  std::string file_;
  std::vector<ConfigProblem> problems_;
};

// Parses `file` as TOML; on a missing file or a syntax error records the problem and throws.
toml::table parse_or_throw(const std::filesystem::path& file, Problems& problems);

// A TOML value rendered back the way it would be written in the file.
std::string render(const toml::node& node);
// A number rendered shortest-round-trip, so cross-field problems quote what was written.
std::string render(double value);
std::string render(int value);
// A TOML value as it must be written after `key = ` to parse back to the same value (strings
// quoted and escaped, tables inline): what Provenance stores and write_profile writes.
// Floats in shortest round-trip digits, arrays as "[ a, b ]", tables inline as "{ k = v }".
std::string toml_value_text(const toml::node& node);
// A key as written in TOML: bare when it can be, else a quoted string.
std::string toml_key_text(std::string_view key);

enum class Need { required, optional };

// One TOML table at key path `path` ("" for the root, "muscle[r_gs]", "gains.ap"). Keys not in
// `allowed` are reported as unknown when the reader is constructed.
class TableReader {
 public:
  TableReader(const toml::table& table, std::string path, Problems& problems,
              std::initializer_list<std::string_view> allowed);

  // Key path of `key` in this table, e.g. "gains.ap.kp".
  std::string key_path(std::string_view key) const;
  const std::string& path() const { return path_; }

  bool has(std::string_view key) const { return table_.get(key) != nullptr; }
  const toml::node* node(std::string_view key) const { return table_.get(key); }

  // Integer or float, finite (nan and inf are rejected).
  std::optional<double> number(std::string_view key, Need need);
  // A TOML integer (PW, channel, direction): "36.0" is rejected, PW is whole microseconds.
  std::optional<int> integer(std::string_view key, Need need);
  std::optional<std::string> string(std::string_view key, Need need);
  const toml::table* table(std::string_view key, Need need);
  const toml::array* array(std::string_view key, Need need);
  // [x, y] of two finite numbers.
  std::optional<Vec2> pair(std::string_view key, Need need);

  // Range rules on a value already read; record a problem and return false when broken.
  bool require_range(std::string_view key, double value, double lo, double hi,
                     std::string_view unit = "");
  void problem(std::string_view key, std::string value, std::string rule);

  Problems& problems() { return problems_; }

 private:
  const toml::node* fetch(std::string_view key, Need need);
  void wrong_type(std::string_view key, const toml::node& n, std::string_view wanted);

  const toml::table& table_;
  std::string path_;
  Problems& problems_;
};

// Parses [x, y] from an array node; records a problem under `key` otherwise.
std::optional<Vec2> read_pair(const toml::node& node, const std::string& key, Problems& problems);

// Reads the site-limit keys of `table` into `limits`. For the site file every key is
// required; for a profile's [limits] every key is optional and each one given must not be
// wider than `site` (the profile may only narrow). `prefix` is "" or "limits".
void read_limits(const toml::table& table, const std::string& prefix, Problems& problems,
                 bool narrowing, const SiteLimits& site, SiteLimits& limits);

}  // namespace stance::config::detail
