// The joint-feedback network file: reading, checking, hashing and writing (joint_network_file.hpp).
#include "config/joint_network_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <bit>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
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
using detail::TableReader;
using detail::render;

// Far above seed 000's 22 hidden neurons and 16 channels; a size beyond it is a corrupt file,
// not a network (and would make the loader allocate whatever the file says).
constexpr int kMaxLayerSize = 1024;

// %.17g, locale-independent.
std::string hash_number(double v) {
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 17);
  return std::string(buf, res.ptr);
}

// Shortest round-trip digits that TOML reads back as a float (never as an integer).
std::string float_text(double v) {
  std::string text = render(v);
  if (text.find_first_of(".eEn") == std::string::npos) text += ".0";
  return text;
}

std::string list_text(const double* v, std::size_t n) {
  std::string out = "[";
  for (std::size_t k = 0; k < n; ++k) out += (k > 0 ? ", " : "") + float_text(v[k]);
  return out + "]";
}
std::string list_text(const std::vector<double>& v) { return list_text(v.data(), v.size()); }

std::string rows_text(const std::vector<double>& v, std::size_t rows, std::size_t cols) {
  std::string out = "[\n";
  for (std::size_t r = 0; r < rows; ++r) out += "  " + list_text(v.data() + r * cols, cols) + ",\n";
  return out + "]";
}

// A flat list of `n` finite numbers at `key`; records a problem and returns nullopt otherwise.
std::optional<std::vector<double>> read_numbers(TableReader& r, std::string_view key, std::size_t n) {
  const toml::array* a = r.array(key, Need::required);
  if (a == nullptr) return std::nullopt;
  if (a->size() != n) {
    r.problem(key, render(*a), "must hold " + std::to_string(n) + " numbers (the [shape]), not " +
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
    r.problem(key, "(" + std::to_string(a->size()) + " rows)",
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
      r.problem(at, render(*a->get(row)),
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
    r.problem(key, "\"" + *v + "\"", std::string("must be \"") + only + "\" in format version 1 (" + why + ")");
  }
}

void read_shape(TableReader& root, JointNetwork& net, bool& ok) {
  const toml::table* t = root.table("shape", Need::required);
  if (t == nullptr) { ok = false; return; }
  TableReader r(*t, "shape", root.problems(), {"inputs", "hidden", "outputs"});
  for (auto [key, field] : {std::pair{"inputs", &net.inputs}, std::pair{"hidden", &net.hidden},
                            std::pair{"outputs", &net.outputs}}) {
    const auto v = r.integer(key, Need::required);
    if (!v) { ok = false; continue; }
    if (*v < 1 || *v > kMaxLayerSize) {
      r.problem(key, render(*v), "a layer size must be in [1, " + render(kMaxLayerSize) + "]");
      ok = false;
      continue;
    }
    *field = static_cast<std::size_t>(*v);
  }
  if (ok && net.inputs != kJointCount) {
    r.problem("inputs", render(static_cast<int>(net.inputs)),
              "must be 9: eq 4's inputs for seed 000's 9 feedback DOF (core/sensors.hpp Joint order)");
    ok = false;
  }
}

void read_normalisation(TableReader& root, JointNetwork& net, bool& ok) {
  const toml::table* t = root.table("normalisation", Need::required);
  if (t == nullptr) { ok = false; return; }
  TableReader r(*t, "normalisation", root.problems(), {"input_lo", "input_hi", "output_lo", "output_hi"});
  struct Pair { const char* lo_key; const char* hi_key; std::size_t n; std::vector<double>* lo; std::vector<double>* hi; };
  for (const Pair& p : {Pair{"input_lo", "input_hi", net.inputs, &net.input_lo, &net.input_hi},
                        Pair{"output_lo", "output_hi", net.outputs, &net.output_lo, &net.output_hi}}) {
    auto lo = read_numbers(r, p.lo_key, p.n);
    auto hi = read_numbers(r, p.hi_key, p.n);
    if (!lo || !hi) { ok = false; continue; }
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
  if (t == nullptr) { ok = false; return; }
  TableReader r(*t, "setpoint", root.problems(), {"angle_rad"});
  auto v = read_numbers(r, "angle_rad", kJointCount);
  if (!v) { ok = false; return; }
  for (std::size_t k = 0; k < kJointCount; ++k) net.setpoint_rad[k] = (*v)[k];
}

void read_layer(TableReader& root, const char* name, std::size_t rows, std::size_t cols,
                std::vector<double>& weights, std::vector<double>& biases, bool& ok) {
  const toml::table* t = root.table(name, Need::required);
  if (t == nullptr) { ok = false; return; }
  TableReader r(*t, name, root.problems(), {"weights", "biases"});
  const std::string what = std::string("one per ") + (std::string(name) == "hidden_layer" ? "hidden neuron" : "output");
  auto w = read_rows(r, "weights", rows, cols, what.c_str());
  auto b = read_numbers(r, "biases", rows);
  if (!w || !b) { ok = false; return; }
  weights = std::move(*w);
  biases = std::move(*b);
}

void read_channels(TableReader& root, JointNetwork& net, bool shape_ok) {
  const toml::array* a = root.array("output", Need::required);
  if (a == nullptr) return;
  if (shape_ok && a->size() != net.outputs) {
    root.problem("output", "(" + std::to_string(a->size()) + " [[output]] tables)",
                 "needs one [[output]] per network output: shape.outputs = " +
                     std::to_string(net.outputs));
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
        r.problem("muscle", "\"" + *m + "\"", "muscle already driven by an earlier output (one output per muscle)");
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
    read_layer(root, "hidden_layer", net.hidden, net.inputs, net.hidden_weights, net.hidden_biases, numbers_ok);
    read_layer(root, "output_layer", net.outputs, net.hidden, net.output_weights, net.output_biases, numbers_ok);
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

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t k = 0; k < a.size(); ++k) {
    if (std::bit_cast<std::uint64_t>(a[k]) != std::bit_cast<std::uint64_t>(b[k])) return false;
  }
  return true;
}

bool same_numbers(const JointNetwork& a, const JointNetwork& b) {
  bool same = a.inputs == b.inputs && a.hidden == b.hidden && a.outputs == b.outputs &&
              same_bits(a.input_lo, b.input_lo) && same_bits(a.input_hi, b.input_hi) &&
              same_bits(a.output_lo, b.output_lo) && same_bits(a.output_hi, b.output_hi) &&
              same_bits(a.hidden_weights, b.hidden_weights) && same_bits(a.hidden_biases, b.hidden_biases) &&
              same_bits(a.output_weights, b.output_weights) && same_bits(a.output_biases, b.output_biases) &&
              a.channels == b.channels;
  for (std::size_t k = 0; k < kJointCount; ++k) {
    same = same && std::bit_cast<std::uint64_t>(a.setpoint_rad[k]) ==
                       std::bit_cast<std::uint64_t>(b.setpoint_rad[k]);
  }
  return same;
}

std::string document_text(const JointNetwork& net) {
  std::string out;
  out += "# stance joint-feedback network (seed 000 000_cc065218b069bf0a.txt §II.D): a static\n"
         "# three-layer network, inputs eq 4's PD sums in core/sensors.hpp's Joint order (rad),\n"
         "# outputs muscle excitations. Format: config/README.md, \"Network file\". Editing a\n"
         "# number without recomputing sha256 makes the file refused at load.\n";
  out += "format_version = " + std::to_string(kJointNetworkFormatVersion) + "\n";
  out += "sha256 = \"" + joint_network_sha256(net) + "\"\n";
  out += "hidden_activation = \"tanh\"\noutput_activation = \"linear\"\n";
  out += "\n[shape]\ninputs = " + std::to_string(net.inputs) + "\nhidden = " + std::to_string(net.hidden) +
         "\noutputs = " + std::to_string(net.outputs) + "\n";
  out += "\n[normalisation]\ninput_lo = " + list_text(net.input_lo) + "\ninput_hi = " + list_text(net.input_hi) +
         "\noutput_lo = " + list_text(net.output_lo) + "\noutput_hi = " + list_text(net.output_hi) + "\n";
  out += "\n[setpoint]\nangle_rad = " + list_text(net.setpoint_rad.data(), kJointCount) + "\n";
  out += "\n[hidden_layer]\nweights = " + rows_text(net.hidden_weights, net.hidden, net.inputs) +
         "\nbiases = " + list_text(net.hidden_biases) + "\n";
  out += "\n[output_layer]\nweights = " + rows_text(net.output_weights, net.outputs, net.hidden) +
         "\nbiases = " + list_text(net.output_biases) + "\n";
  for (const JointNetworkOutput& c : net.channels) {
    // Muscle names are <side>_<abbrev>[_<n>] (the profile loader's rule); quoting is enough.
    out += "\n[[output]]\nmuscle = \"" + c.muscle + "\"\nchannel = " + std::to_string(c.channel) + "\n";
  }
  return out;
}

std::string errno_text() { return std::strerror(errno); }

// Writes `text` to a new unique file beside `out`, flushed to disk; returns its path.
fs::path write_temporary_beside(const fs::path& out, const std::string& text) {
  std::string name = out.string() + ".tmp.XXXXXX";
  const int fd = ::mkstemp(name.data());
  if (fd < 0) {
    throw std::runtime_error("cannot create a temporary file beside " + out.string() + ": " + errno_text());
  }
  const fs::path tmp(name);
  auto fail = [&](const std::string& why) {
    ::close(fd);
    std::error_code ec;
    fs::remove(tmp, ec);
    throw std::runtime_error("cannot write " + tmp.string() + ": " + why);
  };
  const char* data = text.data();
  std::size_t left = text.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, data, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) fail(errno_text());
    data += n;
    left -= static_cast<std::size_t>(n);
  }
  if (::fchmod(fd, 0644) != 0 || ::fsync(fd) != 0) fail(errno_text());
  if (::close(fd) != 0) {
    const std::string why = errno_text();
    std::error_code ec;
    fs::remove(tmp, ec);
    throw std::runtime_error("cannot write " + tmp.string() + ": " + why);
  }
  return tmp;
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
  for (const std::vector<double>* v : {&net.input_lo, &net.input_hi, &net.output_lo, &net.output_hi}) {
    numbers(v->data(), v->size());
  }
  numbers(net.setpoint_rad.data(), kJointCount);
  for (const std::vector<double>* v : {&net.hidden_weights, &net.hidden_biases, &net.output_weights,
                                       &net.output_biases}) {
    numbers(v->data(), v->size());
  }
  return hash.hex();
}

JointNetwork load_joint_network(const fs::path& file) { return load(file, nullptr); }

JointNetwork load_joint_network(const fs::path& file, const std::vector<Muscle>& muscles) {
  return load(file, &muscles);
}

JointNetwork write_joint_network(const JointNetwork& net, const fs::path& out) {
  // The text is written from the vectors' declared shape; a network whose vectors disagree with
  // it cannot be written (and the load-back would not catch a short vector read past its end).
  Problems problems(out.string());
  const struct { const char* key; std::size_t size; std::size_t want; } sizes[] = {
      {"normalisation.input_lo", net.input_lo.size(), net.inputs},
      {"normalisation.input_hi", net.input_hi.size(), net.inputs},
      {"normalisation.output_lo", net.output_lo.size(), net.outputs},
      {"normalisation.output_hi", net.output_hi.size(), net.outputs},
      {"hidden_layer.weights", net.hidden_weights.size(), net.hidden * net.inputs},
      {"hidden_layer.biases", net.hidden_biases.size(), net.hidden},
      {"output_layer.weights", net.output_weights.size(), net.outputs * net.hidden},
      {"output_layer.biases", net.output_biases.size(), net.outputs},
      {"output", net.channels.size(), net.outputs}};
  for (const auto& s : sizes) {
    if (s.size != s.want) {
      problems.add(s.key, "(" + std::to_string(s.size) + " values)",
                   "the shape " + std::to_string(net.inputs) + "-" + std::to_string(net.hidden) + "-" +
                       std::to_string(net.outputs) + " needs " + std::to_string(s.want));
    }
  }
  problems.throw_if_any();
  const fs::path tmp = write_temporary_beside(out, document_text(net));
  try {
    JointNetwork written = load_joint_network(tmp);
    if (!same_numbers(written, net)) {
      throw std::logic_error("write_joint_network: " + tmp.string() +
                             " did not read back bit for bit (a formatting bug)");
    }
    fs::rename(tmp, out);
    written.source_file = out.string();
    return written;
  } catch (const ConfigError& e) {
    std::error_code ec;
    fs::remove(tmp, ec);
    // The problems name the temporary file; the caller knows the file as `out`.
    std::vector<ConfigProblem> renamed = e.problems();
    for (ConfigProblem& p : renamed) {
      if (p.file == tmp.string()) p.file = out.string() + " (as it would have been written)";
    }
    throw ConfigError(std::move(renamed));
  } catch (...) {
    std::error_code ec;
    fs::remove(tmp, ec);
    throw;
  }
}

}  // namespace stance::config
