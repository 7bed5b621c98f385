#pragma once
// Small problem files for the tune tests: one posture, one direction, a few pulls, so one
// evaluation simulates ~20 s of standing and the tests stay fast.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace stance::design::test {

inline std::filesystem::path temp_path(const std::string& name) {
  return std::filesystem::temp_directory_path() / ("stance_design_" + name);
}

inline std::filesystem::path write_text(const std::string& name, const std::string& text) {
  const std::filesystem::path p = temp_path(name);
  std::ofstream(p, std::ios::binary) << text;
  return p;
}

inline std::string slurp(const std::filesystem::path& f) {
  std::ifstream in(f, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// ML kp and ki, S1 erect, RI pulls: the 2-gain sub-problem of issue 12 §3.
inline std::string small_problem(const std::string& parameters = "[parameters.ml]\nkp = [0.0, 0.004]\nki = [0.0, 0.01]\n",
                                 const std::string& algorithm = "name = \"pso_gen\"\npopulation = 4\nbudget = 12\n",
                                 const std::string& seeds = "seeds = [1001]\nreport_seeds = [1, 2, 3]\n") {
  return parameters +
         "\n[evaluation]\npostures = [\"erect\"]\ndirections = [\"ri\"]\npulls_per_direction = 2\n"
         "trials = 1\n" + seeds +
         "\n[objective]\nkind = \"cop\"\n\n[algorithm]\n" + algorithm;
}

}  // namespace stance::design::test
