// The joint-feedback network file: reading, checking and hashing (joint_network_file.hpp);
// joint_network_file_write.cpp writes it.
#include "config/joint_network_file.hpp"

#include <charconv>
#include <cmath>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <system_error>

#include "config/load.hpp"
#include "config/toml_reader.hpp"
#include "core/sha256.hpp"

namespace stance::config {

namespace fs = std::filesystem;

namespace {

using detail::Need;
using detail::Problems;
using detail::render;

// "(<n> <what>)": a count quoted as a problem's value. Built by appending: GCC 12's
// -Wrestrict misfires on "(" + std::to_string(n) once inlined here.
std::string count_text(std::size_t n, const char* what) {
  std::string out = "(";
  out += std::to_string(n);
  out += ' ';
  out += what;
  out += ')';
  return out;
}

using detail::TableReader;

// Far above seed 000's 22 hidden neurons and 16 channels; a size beyond it is a corrupt file,
// not a network (and would make the loader allocate whatever the file says).
constexpr int kMaxLayerSize = 1024;

// %.17g, locale-independent.
std::string hash_number(double v) {
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 17);
  return std::string(buf, res.ptr);
}

// A flat list of `n` finite numbers at `key`; records a problem and returns nullopt otherwise.
std::optional<std::vector<double>> read_numbers(TableReader& r, std::string_view key,
                                                std::size_t n) {
  const toml::array* a = r.array(key, Need::required);
  if (a == nullptr) return std::nullopt;
  if (a->size() != n) {
    r.problem(key, render(*a),
              "must hold " + std::to_string(n) + " numbers (the [shape]), not " +
                  std::to_string(a->size()));
    return std::nullopt;
  }
  std::vector<double> out;
  out.reserve(n);
  for (std::size_t k = 0; k < n; ++k) {
    const toml::node& e = *a->get(k);
    std::optional<double> v;
    if (const auto* i = e.as_integer()) v = static_cast<double>(i->get());
    if (const auto* f = e.as_floating_point()) v = f->get();
    const std::string at = std::string(key) + "[" + std::to_string(k) + "]";
    if (!v) {
      r.problem(at, render(e), "must be a number");
      return std::nullopt;
    }
    if (!std::isfinite(*v)) {
      r.problem(at, render(e), "must be a finite number (nan and inf are not allowed)");
      return std::nullopt;
    }
    out.push_back(*v);
  }
  return out;
}

// `rows` arrays of `cols` numbers each at `key`, flattened row by row.
std::optional<std::vector<double>> read_rows(TableReader& r, std::string_view key, std::size_t rows,
                                             std::size_t cols, const char* what) {
  const toml::array* a = r.array(key, Need::required);
  if (a == nullptr) return std::nullopt;
  if (a->size() != rows) {
    r.problem(key, count_text(a->size(), "rows"),
              "must hold " + std::to_string(rows) + " rows (" + what + "), not " +
                  std::to_string(a->size()));
    return std::nullopt;
  }
  std::vector<double> out;
  out.reserve(rows * cols);
  for (std::size_t row = 0; row < rows; ++row) {
    const std::string at = std::string(key) + "[" + std::to_string(row) + "]";
    const toml::array* ra = a->get(row)->as_array();
    if (ra == nullptr || ra->size() != cols) {
      r.problem(
          at, render(*a->get(row)),
          "must be an array of " + std::to_string(cols) + " numbers (the layer below's size)");
      return std::nullopt;
    }
    for (std::size_t c = 0; c < cols; ++c) {
      const toml::node& e = *ra->get(c);
      std::optional<double> v;
      if (const auto* i = e.as_integer()) v = static_cast<double>(i->get());
      if (const auto* f = e.as_floating_point()) v = f->get();
      if (!v || !std::isfinite(*v)) {
        r.problem(at + "[" + std::to_string(c) + "]", render(e), "must be a finite number");
        return std::nullopt;
      }
      out.push_back(*v);
    }
  }
  return out;
}

void read_string_choice(TableReader& r, std::string_view key, const char* only, const char* why) {
  if (auto v = r.string(key, Need::required); v && *v != only) {
    r.problem(key, "\"" + *v + "\"",
              std::string("must be \"") + only + "\" in format version 1 (" + why + ")");
  }
}

void read_shape(TableReader& root, JointNetwork& net, bool& ok) {
  const toml::table* t = root.table("shape", Need::required);
  if (t == nullptr) {
    ok = false;
    return;
  }
  TableReader r(*t, "shape", root.problems(), {"inputs", "hidden", "outputs"});
  for (auto [key, field] : {std::pair{"inputs", &net.inputs}, std::pair{"hidden", &net.hidden},
                            std::pair{"outputs", &net.outputs}}) {
    const auto v = r.integer(key, Need::required);
    if (!v) {
      ok = false;
      continue;
    }
    if (*v < 1 || *v > kMaxLayerSize) {
      r.problem(key, render(*v), "a layer size must be in [1, " + render(kMaxLayerSize) + "]");
      ok = false;
      continue;
    }
    *field = static_cast<std::size_t>(*v);
  }
  if (ok && net.inputs != kJointCount) {
    r.problem(
        "inputs", render(static_cast<int>(net.inputs)),
        "must be 9: eq 4's inputs for seed 000's 9 feedback DOF (core/sensors.hpp Joint order)");
    ok = false;
  }
}

void read_normalisation(TableReader& root, JointNetwork& net, bool& ok) {
  const toml::table* t = root.table("normalisation", Need::required);
  if (t == nullptr) {
    ok = false;
    return;
  }
  TableReader r(*t, "normalisation", root.problems(),
                {"input_lo", "input_hi", "output_lo", "output_hi"});
  struct Pair {
    const char* lo_key;
    const char* hi_key;
    std::size_t n;
    std::vector<double>* lo;
    std::vector<double>* hi;
  };
  for (const Pair& p :
       {Pair{"input_lo", "input_hi", net.inputs, &net.input_lo, &net.input_hi},
        Pair{"output_lo", "output_hi", net.outputs, &net.output_lo, &net.output_hi}}) {
    auto lo = read_numbers(r, p.lo_key, p.n);
    auto hi = read_numbers(r, p.hi_key, p.n);
    if (!lo || !hi) {
      ok = false;
      continue;
    }
    for (std::size_t k = 0; k < p.n; ++k) {
      if (!((*lo)[k] < (*hi)[k])) {
        r.problem(std::string(p.lo_key) + "[" + std::to_string(k) + "]", render((*lo)[k]),
                  std::string("must be < ") + p.hi_key + "[" + std::to_string(k) + "] = " +
                      render((*hi)[k]) + " (min-max normalisation to [-1, 1] needs lo < hi)");
        ok = false;
      }
    }
    *p.lo = std::move(*lo);
    *p.hi = std::move(*hi);
  }
}

void read_setpoint(TableReader& root, JointNetwork& net, bool& ok) {
  const toml::table* t = root.table("setpoint", Need::required);
  if (t == nullptr) {
    ok = false;
    return;
  }
  TableReader r(*t, "setpoint", root.problems(), {"angle_rad"});
  auto v = read_numbers(r, "angle_rad", kJointCount);
  if (!v) {
    ok = false;
    return;
  }
  for (std::size_t k = 0; k < kJointCount; ++k) net.setpoint_rad[k] = (*v)[k];
}

void read_layer(TableReader& root, const char* name, std::size_t rows, std::size_t cols,
                std::vector<double>& weights, std::vector<double>& biases, bool& ok) {
  const toml::table* t = root.table(name, Need::required);
  if (t == nullptr) {
    ok = false;
    return;
  }
  TableReader r(*t, name, root.problems(), {"weights", "biases"});
  const std::string what =
      std::string("one per ") + (std::string(name) == "hidden_layer" ? "hidden neuron" : "output");
  auto w = read_rows(r, "weights", rows, cols, what.c_str());
  auto b = read_numbers(r, "biases", rows);
  if (!w || !b) {
    ok = false;
    return;
  }
  weights = std::move(*w);
  biases = std::move(*b);
}

void read_channels(TableReader& root, JointNetwork& net, bool shape_ok) {
  const toml::array* a = root.array("output", Need::required);
  if (a == nullptr) return;
  if (shape_ok && a->size() != net.outputs) {
    root.problem(
        "output", count_text(a->size(), "[[output]] tables"),
        "needs one [[output]] per network output: shape.outputs = " + std::to_string(net.outputs));
  }
  std::set<std::string> muscles;
  for (std::size_t k = 0; k < a->size(); ++k) {
    const std::string path = "output[" + std::to_string(k) + "]";
    const toml::table* t = a->get(k)->as_table();
    if (t == nullptr) {
      root.problems().add(path, render(*a->get(k)), "must be an [[output]] table");
      continue;
    }
    TableReader r(*t, path, root.problems(), {"muscle", "channel"});
    JointNetworkOutput out;
    if (auto m = r.string("muscle", Need::required)) {
      out.muscle = *m;
      if (!muscles.insert(*m).second) {
        r.problem("muscle", "\"" + *m + "\"",
                  "muscle already driven by an earlier output (one output per muscle)");
      }
    }
    if (auto c = r.integer("channel", Need::required)) out.channel = *c;
    net.channels.push_back(std::move(out));
  }
}

void check_against_profile(const JointNetwork& net, const std::vector<Muscle>& muscles,
                           Problems& problems) {
  for (std::size_t k = 0; k < net.channels.size(); ++k) {
    const JointNetworkOutput& out = net.channels[k];
    if (out.muscle.empty()) continue;  // already reported
    const std::string path = "output[" + std::to_string(k) + "]";
    const Muscle* found = nullptr;
    for (const Muscle& m : muscles) {
      if (m.name == out.muscle) found = &m;
    }
    if (found == nullptr) {
      std::string names;
      for (const Muscle& m : muscles) names += (names.empty() ? "" : ", ") + m.name;
      problems.add(path + ".muscle", "\"" + out.muscle + "\"",
                   "no [[muscle]] of that name in the profile (its muscles: " + names + ")");
    } else if (found->channel != out.channel) {
      problems.add(path + ".channel", render(out.channel),
                   "the profile's " + out.muscle + " is on channel " + render(found->channel));
    }
  }
}

JointNetwork load(const fs::path& file, const std::vector<Muscle>* muscles) {
  Problems problems(file.string());
  const toml::table root_table = detail::parse_or_throw(file, problems);
  TableReader root(root_table, "", problems,
                   {"format_version", "sha256", "hidden_activation", "output_activation", "shape",
                    "normalisation", "setpoint", "hidden_layer", "output_layer", "output"});
  JointNetwork net;
  net.source_file = file.string();
  if (auto v = root.integer("format_version", Need::required)) {
    net.format_version = *v;
    if (*v != kJointNetworkFormatVersion) {
      root.problem("format_version", render(*v),
                   "this build reads network format version " + render(kJointNetworkFormatVersion));
      problems.throw_if_any();  // the rest of the file may mean something else
    }
  }
  read_string_choice(root, "hidden_activation", "tanh", "MATLAB feedforwardnet's tansig");
  read_string_choice(root, "output_activation", "linear", "MATLAB feedforwardnet's purelin");
  bool shape_ok = true;
  read_shape(root, net, shape_ok);
  bool numbers_ok = shape_ok;
  if (shape_ok) {
    read_normalisation(root, net, numbers_ok);
    read_layer(root, "hidden_layer", net.hidden, net.inputs, net.hidden_weights, net.hidden_biases,
               numbers_ok);
    read_layer(root, "output_layer", net.outputs, net.hidden, net.output_weights, net.output_biases,
               numbers_ok);
  }
  read_setpoint(root, net, numbers_ok);
  read_channels(root, net, shape_ok);
  if (muscles != nullptr) check_against_profile(net, *muscles, problems);
  if (auto sha = root.string("sha256", Need::required)) {
    net.sha256 = *sha;
    if (numbers_ok && problems.empty()) {
      const std::string actual = joint_network_sha256(net);
      if (*sha != actual) {
        root.problem("sha256", "\"" + *sha + "\"",
                     "does not match the file's numbers (their SHA-256 is " + actual +
                         "): the weights, normalisation or setpoint were changed or corrupted");
      }
    }
  }
  problems.throw_if_any();
  return net;
}

}  // namespace

std::string joint_network_sha256(const JointNetwork& net) {
  Sha256 hash;
  hash.update("stance-joint-network " + std::to_string(kJointNetworkFormatVersion) + "\n");
  hash.update(std::to_string(net.inputs) + " " + std::to_string(net.hidden) + " " +
              std::to_string(net.outputs) + "\n");
  auto numbers = [&hash](const double* v, std::size_t n) {
    for (std::size_t k = 0; k < n; ++k) hash.update(hash_number(v[k]) + "\n");
  };
  for (const std::vector<double>* v :
       {&net.input_lo, &net.input_hi, &net.output_lo, &net.output_hi}) {
    numbers(v->data(), v->size());
  }
  numbers(net.setpoint_rad.data(), kJointCount);
  for (const std::vector<double>* v :
       {&net.hidden_weights, &net.hidden_biases, &net.output_weights, &net.output_biases}) {
    numbers(v->data(), v->size());
  }
  return hash.hex();
}

JointNetwork load_joint_network(const fs::path& file) { return load(file, nullptr); }

JointNetwork load_joint_network(const fs::path& file, const std::vector<Muscle>& muscles) {
  return load(file, &muscles);
}

}  // namespace stance::config
