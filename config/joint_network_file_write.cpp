// Writing a joint-feedback network file (joint_network_file.hpp): the text, then a temporary
// file beside the target, loaded back and compared bit for bit before it is renamed over it.
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <bit>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

#include "config/joint_network_file.hpp"
#include "config/load.hpp"
#include "config/temporary_file.hpp"
#include "config/toml_reader.hpp"

namespace stance::config {

namespace fs = std::filesystem;

namespace {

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
              same_bits(a.hidden_weights, b.hidden_weights) &&
              same_bits(a.hidden_biases, b.hidden_biases) &&
              same_bits(a.output_weights, b.output_weights) &&
              same_bits(a.output_biases, b.output_biases) && a.channels == b.channels;
  for (std::size_t k = 0; k < kJointCount; ++k) {
    same = same && std::bit_cast<std::uint64_t>(a.setpoint_rad[k]) ==
                       std::bit_cast<std::uint64_t>(b.setpoint_rad[k]);
  }
  return same;
}

std::string document_text(const JointNetwork& net) {
  std::string out;
  out +=
      "# stance joint-feedback network (seed 000 000_cc065218b069bf0a.txt §II.D): a static\n"
      "# three-layer network, inputs eq 4's PD sums in core/sensors.hpp's Joint order (rad),\n"
      "# outputs muscle excitations. Format: config/README.md, \"Network file\". Editing a\n"
      "# number without recomputing sha256 makes the file refused at load.\n";
  out += "format_version = " + std::to_string(kJointNetworkFormatVersion) + "\n";
  out += "sha256 = \"" + joint_network_sha256(net) + "\"\n";
  out += "hidden_activation = \"tanh\"\noutput_activation = \"linear\"\n";
  out += "\n[shape]\ninputs = " + std::to_string(net.inputs) +
         "\nhidden = " + std::to_string(net.hidden) + "\noutputs = " + std::to_string(net.outputs) +
         "\n";
  out += "\n[normalisation]\ninput_lo = " + list_text(net.input_lo) +
         "\ninput_hi = " + list_text(net.input_hi) + "\noutput_lo = " + list_text(net.output_lo) +
         "\noutput_hi = " + list_text(net.output_hi) + "\n";
  out += "\n[setpoint]\nangle_rad = " + list_text(net.setpoint_rad.data(), kJointCount) + "\n";
  out += "\n[hidden_layer]\nweights = " + rows_text(net.hidden_weights, net.hidden, net.inputs) +
         "\nbiases = " + list_text(net.hidden_biases) + "\n";
  out += "\n[output_layer]\nweights = " + rows_text(net.output_weights, net.outputs, net.hidden) +
         "\nbiases = " + list_text(net.output_biases) + "\n";
  for (const JointNetworkOutput& c : net.channels) {
    // Muscle names are <side>_<abbrev>[_<n>] (the profile loader's rule); quoting is enough.
    out += "\n[[output]]\nmuscle = \"" + c.muscle + "\"\nchannel = " + std::to_string(c.channel) +
           "\n";
  }
  return out;
}

}  // namespace

JointNetwork write_joint_network(const JointNetwork& net, const fs::path& out) {
  // The text is written from the vectors' declared shape; a network whose vectors disagree with
  // it cannot be written (and the load-back would not catch a short vector read past its end).
  Problems problems(out.string());
  const struct {
    const char* key;
    std::size_t size;
    std::size_t want;
  } sizes[] = {{"normalisation.input_lo", net.input_lo.size(), net.inputs},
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
      problems.add(s.key, count_text(s.size, "values"),
                   "the shape " + std::to_string(net.inputs) + "-" + std::to_string(net.hidden) +
                       "-" + std::to_string(net.outputs) + " needs " + std::to_string(s.want));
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
