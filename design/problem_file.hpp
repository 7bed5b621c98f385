#pragma once
// A tuning problem file (issue 12 §3): what `stance-design tune` searches, over which
// evaluation set, for which objective, with which library algorithm. Plain data once loaded;
// every bad value is refused naming the file, key, value and rule (config::ConfigError), so a
// refused problem never starts a tune.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "config/profile.hpp"
#include "core/pull.hpp"

namespace stance::design {

// One searched controller parameter, "ap.kp" ... "ml.n", and its search bounds.
struct SearchedParameter {
  std::string name;
  double lower = 0.0;
  double upper = 0.0;
};

// The parameter names a CoP-controller problem may search (seed 001 §2.4's PID per plane).
const std::vector<std::string>& cop_parameter_names();

enum class ObjectiveKind { ue, cop, weighted };
std::string to_string(ObjectiveKind k);
bool parse_objective_kind(const std::string& s, ObjectiveKind& out);

struct ObjectiveSpec {
  ObjectiveKind kind = ObjectiveKind::cop;
  // `cop`: weights of the cycles of AP pulls (fo, ba) and of ML pulls (ri, le) in the mean
  // CoP RMSD (seed 001's goal is the RI/LE reductions of Table 4).
  double cop_weight_ap = 1.0;
  double cop_weight_ml = 1.0;
  // `weighted`: objective = ue_weight * ue + cop_weight * cop (the declared sum).
  double weighted_ue = 1.0;
  double weighted_cop = 0.0;
  bool weighted_declared = false;  // the file has [objective.weighted]
};

struct EvaluationSet {
  std::vector<std::string> postures;
  std::vector<PullDirection> directions;
  std::size_t pulls_per_direction = 3;
  std::size_t trials = 3;
  std::vector<std::uint64_t> seeds;         // simulation/plan seeds the tune evaluates with
  std::vector<std::uint64_t> report_seeds;  // seeds trials are reported with: never tuned on
};

// Batch-evaluating single-objective pagmo 2.18 algorithms (sga has no bfe in 2.18).
const std::vector<std::string>& algorithm_names();

struct AlgorithmSpec {
  std::string name = "pso_gen";
  std::size_t population = 16;
  std::size_t budget = 0;  // evaluations, counting the initial population
};

struct TuneProblem {
  std::filesystem::path source_file;
  std::vector<SearchedParameter> parameters;  // in the file's canonical order (ap.kp ... ml.n)
  EvaluationSet set;
  ObjectiveSpec objective;
  AlgorithmSpec algorithm;
};

// Loads and validates. Throws config::ConfigError listing every problem: an unknown key or
// parameter, bounds that are not [lower, upper] with lower < upper inside the profile
// loader's limits (gains in [0, 0.1] per mm, n in [2, 20]), an empty or repeated posture or
// direction, a zero count, a seed also in report_seeds, an unknown objective or algorithm,
// a budget of 0 or below the population, a negative weight or weights that sum to 0.
TuneProblem load_tune_problem(const std::filesystem::path& file);

// Checks the problem against the subject: every posture exists. Throws config::ConfigError.
void check_against_profile(const TuneProblem& problem, const config::Profile& profile);

}  // namespace stance::design
