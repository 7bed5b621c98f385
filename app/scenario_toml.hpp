#pragma once
// Internal to app/scenario_file.cpp: path-aware reading of a scenario file's TOML tables, in
// the config loader's manner (config/toml_reader.hpp is config-internal, so not reused): every
// read returns a value or records a config::ConfigProblem (file, dotted key, value as written,
// rule), so one pass reports every problem of the file.
#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <fmt/format.h>
#include <toml++/toml.h>

#include "config/load.hpp"

namespace stance::app::scenario_toml {

inline std::string render(const toml::node& n) {
  if (const auto* s = n.as_string()) return "\"" + s->get() + "\"";
  if (const auto* i = n.as_integer()) return std::to_string(i->get());
  if (const auto* f = n.as_floating_point()) {
    // A float keeps its decimal point, as written: 5.0, not 5.
    const double v = f->get();
    std::string text = fmt::format("{}", v);
    if (std::isfinite(v) && text.find_first_of(".e") == std::string::npos) text += ".0";
    return text;
  }
  if (const auto* b = n.as_boolean()) return b->get() ? "true" : "false";
  if (const auto* a = n.as_array()) {
    std::string out = "[";
    for (std::size_t k = 0; k < a->size(); ++k) out += (k ? ", " : "") + render(*a->get(k));
    return out + "]";
  }
  return n.is_table() ? "(table)" : "(value)";
}

// Collects every problem of one file, in the config loader's format.
class Problems {
 public:
  explicit Problems(std::string file) : file_(std::move(file)) {}
  void add(std::string key, std::string value, std::string rule) {
    list_.push_back({file_, std::move(key), std::move(value), std::move(rule)});
  }
  void throw_if_any() {
    if (!list_.empty()) throw config::ConfigError(std::move(list_));
  }

 private:
  std::string file_;
  std::vector<config::ConfigProblem> list_;
};

// One table at a key path; reports unknown keys and wrongly typed or missing values.
class Table {
 public:
  Table(const toml::table& t, std::string path, Problems& p,
        std::initializer_list<std::string_view> allowed)
      : t_(t), path_(std::move(path)), p_(p) {
    for (auto&& [k, v] : t_) {
      if (std::find(allowed.begin(), allowed.end(), k.str()) != allowed.end()) continue;
      std::string list;
      for (auto a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
      p_.add(key(k.str()), render(v), "unknown key (allowed here: " + list + ")");
    }
  }
  std::string key(std::string_view k) const {
    return path_.empty() ? std::string(k) : path_ + "." + std::string(k);
  }
  bool has(std::string_view k) const { return t_.get(k) != nullptr; }
  void problem(std::string_view k, std::string value, std::string rule) {
    p_.add(key(k), std::move(value), std::move(rule));
  }
  std::string value_text(std::string_view k) const {
    const toml::node* n = t_.get(k);
    return n ? render(*n) : "(missing)";
  }

  std::optional<double> number(std::string_view k, bool required) {
    const toml::node* n = get(k, required);
    if (!n) return std::nullopt;
    double v = 0.0;
    if (const auto* i = n->as_integer()) {
      v = static_cast<double>(i->get());
    } else if (const auto* f = n->as_floating_point()) {
      v = f->get();
    } else {
      problem(k, render(*n), "must be a number");
      return std::nullopt;
    }
    if (!std::isfinite(v)) {
      problem(k, render(*n), "must be a finite number (nan and inf are not allowed)");
      return std::nullopt;
    }
    return v;
  }
  std::optional<std::string> string(std::string_view k, bool required) {
    const toml::node* n = get(k, required);
    if (!n) return std::nullopt;
    if (const auto* s = n->as_string()) return s->get();
    problem(k, render(*n), "must be a string");
    return std::nullopt;
  }
  std::optional<bool> boolean(std::string_view k) {
    const toml::node* n = get(k, false);
    if (!n) return std::nullopt;
    if (const auto* b = n->as_boolean()) return b->get();
    problem(k, render(*n), "must be true or false");
    return std::nullopt;
  }
  const toml::node* get(std::string_view k, bool required) {
    const toml::node* n = t_.get(k);
    if (!n && required) problem(k, "(missing)", "required key is missing");
    return n;
  }

 private:
  const toml::table& t_;
  std::string path_;
  Problems& p_;
};


}  // namespace stance::app::scenario_toml
