#pragma once
// The joint-feedback network file (issue 14): seed 000's (000_cc065218b069bf0a.txt §II.D)
// static three-layer network as versioned TOML text, with its normalisation, the erect
// setpoint it was trained about, its channel map and a SHA-256 of its numbers. Format
// version 1 (config/README.md, "Network file"):
//
//   format_version = 1
//   sha256 = "<64 lower-case hex digits: joint_network_sha256 below>"
//   hidden_activation = "tanh"     # the only values version 1 accepts: MATLAB
//   output_activation = "linear"   # feedforwardnet's tansig / purelin defaults
//   [shape]          inputs = 9, hidden = 22, outputs = 16   (inputs must be 9: Joint order)
//   [normalisation]  input_lo, input_hi (inputs numbers), output_lo, output_hi (outputs)
//   [setpoint]       angle_rad (9 numbers, Joint order)
//   [hidden_layer]   weights (hidden rows of inputs numbers), biases (hidden)
//   [output_layer]   weights (outputs rows of hidden numbers), biases (outputs)
//   [[output]]       muscle = "<profile muscle>", channel = <its stimulator channel>;
//                    one per output, in output order
//
// A file is refused, naming it and the key, when a shape, normalisation (lo >= hi, not
// finite, wrong length), weight (not finite, wrong length), channel (unknown muscle, a
// channel that is not that muscle's, a muscle twice) or the checksum does not hold.
#include <filesystem>
#include <string>
#include <vector>

#include "config/profile.hpp"

namespace stance::config {

inline constexpr int kJointNetworkFormatVersion = 1;

// SHA-256 (core/sha256.hpp) of this ASCII text, built from the numbers (not the file's
// text, so reformatting a file does not change it):
//   "stance-joint-network 1\n"
//   "<inputs> <hidden> <outputs>\n"                    (decimal integers)
//   then one line "<x>\n" per number, x printed as printf's %.17g (std::to_chars, general,
//   precision 17: exact for every double, "-0" for negative zero), in this order:
//   input_lo, input_hi, output_lo, output_hi, setpoint angle_rad, hidden_layer weights (row
//   by row), hidden_layer biases, output_layer weights (row by row), output_layer biases.
// The channel map is not hashed: it is checked against the profile's muscles instead.
std::string joint_network_sha256(const JointNetwork& net);

// Loads and checks one network file; every problem names `file`. The channel map is checked
// for duplicates only. Throws ConfigError.
JointNetwork load_joint_network(const std::filesystem::path& file);
// As above, and every [[output]] must name one of `muscles` with that muscle's channel.
JointNetwork load_joint_network(const std::filesystem::path& file,
                                const std::vector<Muscle>& muscles);

// Writes `net` (its sha256 recomputed; its source_file ignored) to a temporary file beside
// `out`, loads it back, requires the loaded numbers to equal `net`'s bit for bit, then renames
// it over `out`. Throws ConfigError when `net` itself would be refused (naming `out`), or
// std::runtime_error when the file cannot be written; either way `out` is left as it was.
// Returns the network as loaded back.
JointNetwork write_joint_network(const JointNetwork& net, const std::filesystem::path& out);

}  // namespace stance::config
