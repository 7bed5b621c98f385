// The joint-feedback network file (config/joint_network_file.hpp): the documented checksum
// bytes, a write/load round trip equal bit for bit, and the refusal, naming the file and the
// key, of a changed weight (checksum), a wrong shape, a bad normalisation and a bad channel.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <limits>
#include <numbers>
#include <string>

#include "config/joint_network_file.hpp"
#include "config_fixture.hpp"
#include "core/sha256.hpp"

namespace stance::config::testing {
namespace {

// 9-3-2 with numbers that stress the text round trip: thirds, pi, tiny and huge magnitudes,
// negative zero, a value 1 ulp above 0.1. Its outputs drive kValidProfile's r_gs (channel 13)
// and l_am (channel 1).
JointNetwork awkward_network() {
  JointNetwork n;
  n.inputs = 9;
  n.hidden = 3;
  n.outputs = 2;
  for (int k = 0; k < 9; ++k) {
    n.input_lo.push_back(-0.3 - k / 7.0);
    n.input_hi.push_back(0.2 + k / 3.0);
  }
  n.output_lo = {0.0, 1e-3};
  n.output_hi = {1.0, 0.75};
  for (int k = 0; k < 27; ++k) n.hidden_weights.push_back(std::sin(k + 0.5) / 3.0);
  n.hidden_weights[4] = -0.0;
  n.hidden_weights[5] = 1e-300;
  n.hidden_weights[6] = 6.02214076e23;
  n.hidden_weights[7] = std::nextafter(0.1, 1.0);
  n.hidden_biases = {std::numbers::pi, -1.0 / 3.0, 2.0};
  for (int k = 0; k < 6; ++k) n.output_weights.push_back(std::cos(k * 1.1) * 1.7);
  n.output_biases = {-0.25, 1.0 / 7.0};
  n.setpoint_rad = {0.02, -0.01, -0.01, 0.0, 0.0, 0.05, 0.05, 0.001, -0.001};
  n.channels = {{"r_gs", 13}, {"l_am", 1}};
  return n;
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t k = 0; k < a.size(); ++k) {
    if (std::bit_cast<std::uint64_t>(a[k]) != std::bit_cast<std::uint64_t>(b[k])) return false;
  }
  return true;
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

Profile load_valid_profile(const TempConfig& dir) {
  const SiteLimits limits = load_limits(dir.write("limits.toml", kTestLimits));
  return load_profile(dir.write("subjects/T1.toml", kValidProfile), limits);
}

// Loads `text` as a network file against kValidProfile's muscles; returns the problems.
std::vector<ConfigProblem> problems_loading_network(const std::string& text,
                                                    fs::path* where = nullptr) {
  TempConfig dir("_net");
  const Profile profile = load_valid_profile(dir);
  const fs::path file = dir.write("subjects/net.toml", text);
  if (where != nullptr) *where = file;
  try {
    load_joint_network(file, profile.muscles);
  } catch (const ConfigError& e) {
    for (const auto& p : e.problems()) EXPECT_EQ(p.file, file.string()) << p.message();
    return e.problems();
  }
  ADD_FAILURE() << "the network file loaded, but it should have been refused";
  return {};
}

std::string written_text(const JointNetwork& n) {
  TempConfig dir("_text");
  return read_text(write_joint_network(n, dir.root() / "net.toml").source_file);
}

TEST(JointNetworkFile, ChecksumIsSha256OfTheDocumentedText) {
  const JointNetwork n = awkward_network();
  // The bytes joint_network_sha256 documents, rebuilt here with printf's %.17g.
  std::string text = "stance-joint-network 1\n9 3 2\n";
  auto add = [&text](const double* v, std::size_t count) {
    for (std::size_t k = 0; k < count; ++k) {
      char buf[64];
      std::snprintf(buf, sizeof buf, "%.17g\n", v[k]);
      text += buf;
    }
  };
  for (const auto* v : {&n.input_lo, &n.input_hi, &n.output_lo, &n.output_hi})
    add(v->data(), v->size());
  add(n.setpoint_rad.data(), n.setpoint_rad.size());
  for (const auto* v : {&n.hidden_weights, &n.hidden_biases, &n.output_weights, &n.output_biases}) {
    add(v->data(), v->size());
  }
  EXPECT_NE(text.find("\n-0\n"), std::string::npos) << "negative zero is hashed as -0";
  EXPECT_EQ(joint_network_sha256(n), sha256_hex(text));
}

TEST(JointNetworkFile, WriteThenLoadIsEqualBitForBit) {
  TempConfig dir("_rt");
  const Profile profile = load_valid_profile(dir);
  const JointNetwork n = awkward_network();
  const fs::path file = dir.root() / "subjects" / "net.toml";
  const JointNetwork written = write_joint_network(n, file);
  EXPECT_EQ(written.source_file, file.string());
  const JointNetwork loaded = load_joint_network(file, profile.muscles);
  EXPECT_EQ(loaded.sha256, joint_network_sha256(n));
  EXPECT_EQ(loaded.inputs, 9u);
  EXPECT_EQ(loaded.hidden, 3u);
  EXPECT_EQ(loaded.outputs, 2u);
  EXPECT_TRUE(same_bits(loaded.input_lo, n.input_lo));
  EXPECT_TRUE(same_bits(loaded.input_hi, n.input_hi));
  EXPECT_TRUE(same_bits(loaded.output_lo, n.output_lo));
  EXPECT_TRUE(same_bits(loaded.output_hi, n.output_hi));
  EXPECT_TRUE(same_bits(loaded.hidden_weights, n.hidden_weights));
  EXPECT_TRUE(same_bits(loaded.hidden_biases, n.hidden_biases));
  EXPECT_TRUE(same_bits(loaded.output_weights, n.output_weights));
  EXPECT_TRUE(same_bits(loaded.output_biases, n.output_biases));
  EXPECT_TRUE(std::signbit(loaded.hidden_weights[4]));
  EXPECT_TRUE(same_bits({loaded.setpoint_rad.begin(), loaded.setpoint_rad.end()},
                        {n.setpoint_rad.begin(), n.setpoint_rad.end()}));
  EXPECT_EQ(loaded.channels, n.channels);
  // Writing what was loaded gives the same bytes: the file is a fixed point.
  EXPECT_EQ(written_text(loaded), read_text(file));
  // No temporary file is left beside it.
  int entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir.root())) ++entries;
  EXPECT_EQ(entries, 2) << "limits.toml and subjects/ only";
}

TEST(JointNetworkFile, AChangedWeightIsRefusedByTheChecksumNamingTheFile) {
  const std::string text = written_text(awkward_network());
  // The first hidden weight (sin(0.5) / 3 = 0.1598...) as the file writes it; change its last
  // digit.
  const std::string head = "[hidden_layer]\nweights = [\n  [";
  const auto at = text.find(head);
  ASSERT_NE(at, std::string::npos) << text;
  const auto start = at + head.size();
  const std::string weight = text.substr(start, text.find(',', start) - start);
  ASSERT_EQ(weight.rfind("0.1598", 0), 0u) << weight;
  std::string changed = weight;
  changed.back() = changed.back() == '1' ? '2' : '1';
  fs::path file;
  const auto problems = problems_loading_network(replaced(text, weight, changed), &file);
  EXPECT_TRUE(HasProblem(problems, "sha256", "\"", "does not match the file's numbers"));
  ASSERT_FALSE(problems.empty());
  EXPECT_NE(ConfigError(problems).what(), std::string());
  EXPECT_NE(std::string(ConfigError(problems).what()).find(file.string()), std::string::npos);
}

TEST(JointNetworkFile, AWrongShapeIsRefused) {
  const std::string text = written_text(awkward_network());
  EXPECT_TRUE(HasProblem(problems_loading_network(replaced(text, "hidden = 3", "hidden = 4")),
                         "hidden_layer.weights", "3 rows", "must hold 4 rows"));
  EXPECT_TRUE(HasProblem(problems_loading_network(replaced(text, "inputs = 9", "inputs = 8")),
                         "shape.inputs", "8", "must be 9"));
  EXPECT_TRUE(HasProblem(problems_loading_network(replaced(text, "outputs = 2", "outputs = 3")),
                         "output", "2 [[output]] tables", "one [[output]] per network output"));
  EXPECT_TRUE(
      HasProblem(problems_loading_network(replaced(text, "biases = [-0.25, ", "biases = [")),
                 "output_layer.biases", "", "must hold 2 numbers"));
  EXPECT_TRUE(HasProblem(
      problems_loading_network(replaced(text, "format_version = 1", "format_version = 2")),
      "format_version", "2", "reads network format version 1"));
  EXPECT_TRUE(HasProblem(problems_loading_network(replaced(text, "hidden_activation = \"tanh\"",
                                                           "hidden_activation = \"logsig\"")),
                         "hidden_activation", "logsig", "must be \"tanh\""));
}

TEST(JointNetworkFile, ABadNormalisationIsRefused) {
  JointNetwork n = awkward_network();
  const std::string text = written_text(n);
  const std::string hi0 = "output_hi = [1.0, ";
  EXPECT_TRUE(HasProblem(problems_loading_network(replaced(text, hi0, "output_hi = [0.0, ")),
                         "normalisation.output_lo[0]", "0", "must be < output_hi[0] = 0"));
  EXPECT_TRUE(HasProblem(problems_loading_network(replaced(text, hi0, "output_hi = [nan, ")),
                         "normalisation.output_hi[0]", "nan", "finite"));
}

TEST(JointNetworkFile, ABadChannelIsRefused) {
  const std::string text = written_text(awkward_network());
  EXPECT_TRUE(HasProblem(
      problems_loading_network(replaced(text, "\"l_am\"", "\"r_xx\"")), "output[1].muscle", "r_xx",
      "no [[muscle]] of that name in the profile (its muscles: r_gs, l_gx, l_am)"));
  EXPECT_TRUE(HasProblem(problems_loading_network(replaced(text, "\"l_am\"", "\"r_gs\"")),
                         "output[1].muscle", "r_gs", "already driven by an earlier output"));
  EXPECT_TRUE(HasProblem(problems_loading_network(replaced(text, "channel = 13", "channel = 12")),
                         "output[0].channel", "12", "the profile's r_gs is on channel 13"));
}

TEST(JointNetworkFile, AnInconsistentNetworkIsNotWrittenAndLeavesTheTarget) {
  TempConfig dir("_bad");
  const fs::path out = dir.root() / "net.toml";
  JointNetwork n = awkward_network();
  n.hidden_biases.pop_back();
  try {
    write_joint_network(n, out);
    ADD_FAILURE() << "written";
  } catch (const ConfigError& e) {
    EXPECT_TRUE(HasProblem(e.problems(), "hidden_layer.biases", "2 values", "needs 3"));
    EXPECT_EQ(e.problems().front().file, out.string());
  }
  n = awkward_network();
  n.output_hi[1] = n.output_lo[1];  // lo >= hi: refused by the load-back, nothing renamed
  EXPECT_THROW(write_joint_network(n, out), ConfigError);
  EXPECT_FALSE(fs::exists(out));
  int entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir.root())) ++entries;
  EXPECT_EQ(entries, 1) << "only subjects/: no temporary file left";
}

}  // namespace
}  // namespace stance::config::testing
