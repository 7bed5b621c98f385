#include "config/toml_reader.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <sstream>
#include <system_error>

namespace stance::config::detail {

void Problems::add(std::string key, std::string value, std::string rule) {
  problems_.push_back({file_, std::move(key), std::move(value), std::move(rule)});
}

void Problems::throw_if_any() {
  if (!problems_.empty()) throw ConfigError(std::move(problems_));
}

toml::table parse_or_throw(const std::filesystem::path& file, Problems& problems) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) {
    problems.add("", file.string(), "file does not exist or is not a regular file");
    problems.throw_if_any();
  }
  try {
    return toml::parse_file(file.string());
  } catch (const toml::parse_error& e) {
    std::ostringstream where;
    where << "not valid TOML: " << e.description() << " (line " << e.source().begin.line
          << ", column " << e.source().begin.column << ")";
    problems.add("", "", where.str());
    problems.throw_if_any();
  }
  return {};  // unreachable: throw_if_any threw
}

std::string render(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  // Shortest round-trip digits, in fixed notation for the magnitudes a profile holds (to_chars'
  // own choice would print 100000 as 1e+05).
  const double magnitude = std::abs(value);
  const auto format = (magnitude == 0.0 || (magnitude >= 1e-6 && magnitude < 1e15))
                          ? std::chars_format::fixed
                          : std::chars_format::general;
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, value, format);
  return std::string(buf, res.ptr);
}

std::string render(int value) { return std::to_string(value); }

std::string render(const toml::node& node) {
  if (const auto* s = node.as_string()) return "\"" + s->get() + "\"";
  if (const auto* i = node.as_integer()) return std::to_string(i->get());
  if (const auto* f = node.as_floating_point()) return render(f->get());
  if (const auto* b = node.as_boolean()) return b->get() ? "true" : "false";
  if (const auto* a = node.as_array()) {
    std::string out = "[";
    for (std::size_t k = 0; k < a->size(); ++k) {
      if (k > 0) out += ", ";
      out += render(*a->get(k));
    }
    return out + "]";
  }
  if (node.is_table()) return "(table)";
  std::ostringstream os;  // dates and times: toml++ prints them as written
  node.visit([&os](const auto& v) { os << v; });
  return os.str();
}

namespace {
// Strings, integers, booleans, dates and times as toml++ writes them (format_flags::none: basic
// strings with escapes, on one line).
std::string scalar_text(const toml::node& node) {
  toml::table wrapper;
  wrapper.insert("v", node);
  std::ostringstream os;
  os << toml::toml_formatter{wrapper, toml::format_flags::none};
  std::string text = os.str();
  constexpr std::string_view prefix = "v = ";
  if (text.compare(0, prefix.size(), prefix) == 0) text.erase(0, prefix.size());
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
  return text;
}
}  // namespace

std::string toml_key_text(std::string_view key) {
  const bool bare = !key.empty() && std::all_of(key.begin(), key.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
           c == '-';
  });
  return bare ? std::string(key) : scalar_text(toml::value<std::string>(std::string(key)));
}

std::string toml_value_text(const toml::node& node) {
  if (const auto* f = node.as_floating_point()) {
    // Shortest round-trip digits (toml++ writes 17 significant ones: 0.1 as
    // 0.10000000000000001), and a float stays a float: "1" would read back as an integer.
    std::string text = render(f->get());
    if (text.find_first_of(".eEn") == std::string::npos) text += ".0";
    return text;
  }
  if (const auto* a = node.as_array()) {
    if (a->empty()) return "[]";
    std::string out = "[ ";
    for (std::size_t k = 0; k < a->size(); ++k) {
      if (k > 0) out += ", ";
      out += toml_value_text(*a->get(k));
    }
    return out + " ]";
  }
  if (const auto* t = node.as_table()) {
    if (t->empty()) return "{}";
    std::string out = "{ ";
    bool first = true;
    for (auto&& [key, value] : *t) {
      if (!first) out += ", ";
      first = false;
      out.append(toml_key_text(key.str())).append(" = ").append(toml_value_text(value));
    }
    return out + " }";
  }
  return scalar_text(node);
}

namespace {
std::string type_name(const toml::node& n) {
  switch (n.type()) {
    case toml::node_type::string: return "a string";
    case toml::node_type::integer: return "an integer";
    case toml::node_type::floating_point: return "a float";
    case toml::node_type::boolean: return "a boolean";
    case toml::node_type::array: return "an array";
    case toml::node_type::table: return "a table";
    default: return "a date/time";
  }
}

std::string join(std::initializer_list<std::string_view> names) {
  std::string out;
  for (auto n : names) {
    if (!out.empty()) out += ", ";
    out += n;
  }
  return out;
}
}  // namespace

TableReader::TableReader(const toml::table& table, std::string path, Problems& problems,
                         std::initializer_list<std::string_view> allowed)
    : table_(table), path_(std::move(path)), problems_(problems) {
  for (auto&& [key, value] : table_) {
    bool known = false;
    for (auto a : allowed) known = known || key.str() == a;
    if (!known) {
      problems_.add(key_path(key.str()), render(value),
                    "unknown key (allowed here: " + join(allowed) + ")");
    }
  }
}

std::string TableReader::key_path(std::string_view key) const {
  if (path_.empty()) return std::string(key);
  return path_ + "." + std::string(key);
}

void TableReader::problem(std::string_view key, std::string value, std::string rule) {
  problems_.add(key_path(key), std::move(value), std::move(rule));
}

void TableReader::wrong_type(std::string_view key, const toml::node& n, std::string_view wanted) {
  problem(key, render(n), "must be " + std::string(wanted) + ", not " + type_name(n));
}

const toml::node* TableReader::fetch(std::string_view key, Need need) {
  const toml::node* n = table_.get(key);
  if (n == nullptr && need == Need::required) problem(key, kMissing, "required key is missing");
  return n;
}

std::optional<double> TableReader::number(std::string_view key, Need need) {
  const toml::node* n = fetch(key, need);
  if (n == nullptr) return std::nullopt;
  double v = 0.0;
  if (const auto* i = n->as_integer()) {
    v = static_cast<double>(i->get());
  } else if (const auto* f = n->as_floating_point()) {
    v = f->get();
  } else {
    wrong_type(key, *n, "a number");
    return std::nullopt;
  }
  if (!std::isfinite(v)) {
    problem(key, render(*n), "must be a finite number (nan and inf are not allowed)");
    return std::nullopt;
  }
  return v;
}

std::optional<int> TableReader::integer(std::string_view key, Need need) {
  const toml::node* n = fetch(key, need);
  if (n == nullptr) return std::nullopt;
  const auto* i = n->as_integer();
  if (i == nullptr) {
    wrong_type(key, *n, "an integer");
    return std::nullopt;
  }
  const auto v = i->get();
  if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max()) {
    problem(key, render(*n), "integer out of range");
    return std::nullopt;
  }
  return static_cast<int>(v);
}

std::optional<std::string> TableReader::string(std::string_view key, Need need) {
  const toml::node* n = fetch(key, need);
  if (n == nullptr) return std::nullopt;
  const auto* s = n->as_string();
  if (s == nullptr) {
    wrong_type(key, *n, "a string");
    return std::nullopt;
  }
  return s->get();
}

const toml::table* TableReader::table(std::string_view key, Need need) {
  const toml::node* n = fetch(key, need);
  if (n == nullptr) return nullptr;
  const auto* t = n->as_table();
  if (t == nullptr) wrong_type(key, *n, "a table");
  return t;
}

const toml::array* TableReader::array(std::string_view key, Need need) {
  const toml::node* n = fetch(key, need);
  if (n == nullptr) return nullptr;
  const auto* a = n->as_array();
  if (a == nullptr) wrong_type(key, *n, "an array");
  return a;
}

std::optional<Vec2> read_pair(const toml::node& node, const std::string& key, Problems& problems) {
  const auto* a = node.as_array();
  if (a == nullptr || a->size() != 2) {
    problems.add(key, render(node), "must be an [x, y] pair of numbers");
    return std::nullopt;
  }
  double xy[2] = {0.0, 0.0};
  for (std::size_t k = 0; k < 2; ++k) {
    const toml::node& e = *a->get(k);
    if (const auto* i = e.as_integer()) {
      xy[k] = static_cast<double>(i->get());
    } else if (const auto* f = e.as_floating_point()) {
      xy[k] = f->get();
    } else {
      problems.add(key, render(node), "must be an [x, y] pair of numbers");
      return std::nullopt;
    }
    if (!std::isfinite(xy[k])) {
      problems.add(key, render(node), "coordinates must be finite (nan and inf are not allowed)");
      return std::nullopt;
    }
  }
  return Vec2{xy[0], xy[1]};
}

std::optional<Vec2> TableReader::pair(std::string_view key, Need need) {
  const toml::node* n = fetch(key, need);
  if (n == nullptr) return std::nullopt;
  return read_pair(*n, key_path(key), problems_);
}

bool TableReader::require_range(std::string_view key, double value, double lo, double hi,
                                std::string_view unit) {
  if (value >= lo && value <= hi) return true;
  // Built by append: GCC 12's -Wrestrict misfires on `" " + std::string(...)` at -O3.
  std::string rule = "must be in [";
  rule.append(render(lo)).append(", ").append(render(hi)).append("]");
  if (!unit.empty()) rule.append(" ").append(unit);
  problem(key, render(value), std::move(rule));
  return false;
}

}  // namespace stance::config::detail
