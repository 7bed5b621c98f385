#include "design/problem_file.hpp"

#include <fmt/format.h>
#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

#include "config/load.hpp"

namespace stance::design {

namespace {

// The profile loader's limits (config/load_profile.cpp): a gain above 0.1 per mm or below 0,
// or a derivative filter constant outside [2, 20] (seed 001 §2.4), would be refused there, so
// a search must not propose it.
constexpr double kGainMaxPerMm = 0.1;
constexpr double kFilterNMin = 2.0, kFilterNMax = 20.0;
constexpr std::size_t kPopulationMin = 4;  // pso_gen needs neighbours, gaco a kernel

std::string render(const toml::node& n) {
  if (n.is_string()) return '"' + n.value<std::string>().value_or("") + '"';
  if (n.is_table()) return "{...}";
  if (n.is_integer()) return std::to_string(n.value<std::int64_t>().value_or(0));
  if (n.is_floating_point()) return fmt::format("{}", n.value<double>().value_or(0.0));
  if (n.is_boolean()) return n.value<bool>().value_or(false) ? "true" : "false";
  if (const toml::array* a = n.as_array()) {
    std::string out = "[";
    for (std::size_t i = 0; i < a->size(); ++i) {
      if (i > 0) out += ", ";
      out += render((*a)[i]);
    }
    return out + "]";
  }
  return "(value)";
}

std::string render(double v) { return fmt::format("{}", v); }  // shortest round-trip

class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}
  void problem(const std::string& key, const std::string& value, const std::string& rule) {
    problems_.push_back({file_, key, value, rule});
  }
  void unknown_keys(const toml::table& t, const std::string& path,
                    std::initializer_list<std::string_view> allowed) {
    for (const auto& [k, v] : t) {
      if (std::find(allowed.begin(), allowed.end(), k.str()) == allowed.end()) {
        problem(join(path, std::string(k.str())), render(v), "unknown key");
      }
    }
  }
  static std::string join(const std::string& path, const std::string& key) {
    return path.empty() ? key : path + "." + key;
  }
  const toml::table* table(const toml::table& t, const std::string& path, std::string_view key,
                           bool required) {
    const toml::node* n = t.get(key);
    if (n == nullptr) {
      if (required) problem(join(path, std::string(key)), "(missing)", "required table");
      return nullptr;
    }
    if (!n->is_table()) {
      problem(join(path, std::string(key)), render(*n), "must be a table");
      return nullptr;
    }
    return n->as_table();
  }
  std::optional<double> number(const toml::table& t, const std::string& path, std::string_view key,
                               bool required) {
    const toml::node* n = t.get(key);
    const std::string k = join(path, std::string(key));
    if (n == nullptr) {
      if (required) problem(k, "(missing)", "required number");
      return std::nullopt;
    }
    if (!n->is_number()) {
      problem(k, render(*n), "must be a number");
      return std::nullopt;
    }
    const double v = n->value<double>().value_or(0.0);
    if (!std::isfinite(v)) {
      problem(k, render(*n), "must be finite");
      return std::nullopt;
    }
    return v;
  }
  std::optional<std::int64_t> integer(const toml::table& t, const std::string& path,
                                      std::string_view key, bool required) {
    const toml::node* n = t.get(key);
    const std::string k = join(path, std::string(key));
    if (n == nullptr) {
      if (required) problem(k, "(missing)", "required integer");
      return std::nullopt;
    }
    if (!n->is_integer()) {
      problem(k, render(*n), "must be an integer");
      return std::nullopt;
    }
    return n->value<std::int64_t>();
  }
  std::optional<std::string> string(const toml::table& t, const std::string& path,
                                    std::string_view key, bool required) {
    const toml::node* n = t.get(key);
    const std::string k = join(path, std::string(key));
    if (n == nullptr) {
      if (required) problem(k, "(missing)", "required string");
      return std::nullopt;
    }
    if (!n->is_string()) {
      problem(k, render(*n), "must be a string");
      return std::nullopt;
    }
    return n->value<std::string>();
  }
  const toml::array* array(const toml::table& t, const std::string& path, std::string_view key,
                           bool required) {
    const toml::node* n = t.get(key);
    if (n == nullptr) {
      if (required) problem(join(path, std::string(key)), "(missing)", "required array");
      return nullptr;
    }
    if (!n->is_array()) {
      problem(join(path, std::string(key)), render(*n), "must be an array");
      return nullptr;
    }
    return n->as_array();
  }
  void throw_if_any() {
    if (!problems_.empty()) throw config::ConfigError(problems_);
  }
  const std::string& file() const { return file_; }

 private:
  std::string file_;
  std::vector<config::ConfigProblem> problems_;
};

void read_parameters(Reader& r, const toml::table& root, TuneProblem& p) {
  const toml::table* t = r.table(root, "", "parameters", true);
  if (t == nullptr) return;
  r.unknown_keys(*t, "parameters", {"ap", "ml"});
  for (const char* plane : {"ap", "ml"}) {
    const toml::table* pt = r.table(*t, "parameters", plane, false);
    if (pt == nullptr) continue;
    const std::string path = std::string("parameters.") + plane;
    r.unknown_keys(*pt, path, {"kp", "kd", "ki", "n"});
    for (const char* gain : {"kp", "kd", "ki", "n"}) {
      const toml::array* a = r.array(*pt, path, gain, false);
      if (a == nullptr) continue;
      const std::string key = Reader::join(path, gain);
      if (a->size() != 2 || !(*a)[0].is_number() || !(*a)[1].is_number()) {
        r.problem(key, render(*a), "must be [lower, upper], two numbers");
        continue;
      }
      const double lo = (*a)[0].value<double>().value_or(0.0);
      const double hi = (*a)[1].value<double>().value_or(0.0);
      const bool is_n = std::string(gain) == "n";
      const double min = is_n ? kFilterNMin : 0.0;
      const double max = is_n ? kFilterNMax : kGainMaxPerMm;
      if (!std::isfinite(lo) || !std::isfinite(hi)) {
        r.problem(key, render(*a), "bounds must be finite");
      } else if (!(lo < hi)) {
        r.problem(key, render(*a), "lower bound must be below upper bound (inverted or empty range)");
      } else if (lo < min || hi > max) {
        r.problem(key, render(*a),
                  is_n ? "must lie in [2, 20]: the derivative filter constant the profile loader accepts (seed 001 §2.4)"
                       : "must lie in [0, 0.1] per mm of CoP: the gains the profile loader accepts (seed 001 Table 3 is x1e-3)");
      } else {
        p.parameters.push_back({std::string(plane) + "." + gain, lo, hi});
      }
    }
  }
  std::size_t declared = 0;
  for (const char* plane : {"ap", "ml"}) {
    if (const toml::node* n = t->get(plane); n != nullptr && n->is_table()) declared += n->as_table()->size();
  }
  if (declared == 0) {
    r.problem("parameters", "{}", "declares no parameter to search (known: ap.kp ap.kd ap.ki ap.n ml.kp ml.kd ml.ki ml.n)");
  }
}

std::vector<std::uint64_t> read_seeds(Reader& r, const toml::table& t, const char* key) {
  std::vector<std::uint64_t> seeds;
  const toml::array* a = r.array(t, "evaluation", key, true);
  if (a == nullptr) return seeds;
  const std::string k = std::string("evaluation.") + key;
  if (a->empty()) r.problem(k, "[]", "must list at least one seed");
  for (const toml::node& n : *a) {
    if (!n.is_integer() || n.value<std::int64_t>().value_or(-1) < 0) {
      r.problem(k, render(*a), "seeds must be non-negative integers");
      return {};
    }
    seeds.push_back(static_cast<std::uint64_t>(*n.value<std::int64_t>()));
  }
  if (std::set<std::uint64_t>(seeds.begin(), seeds.end()).size() != seeds.size()) {
    r.problem(k, render(*a), "a seed is repeated");
  }
  return seeds;
}

std::size_t positive_count(Reader& r, const toml::table& t, const std::string& path,
                           const char* key, std::size_t fallback, bool required) {
  auto v = r.integer(t, path, key, required);
  if (!v) return fallback;
  if (*v < 1) {
    r.problem(Reader::join(path, key), std::to_string(*v), "must be at least 1");
    return fallback;
  }
  return static_cast<std::size_t>(*v);
}

void read_evaluation(Reader& r, const toml::table& root, TuneProblem& p) {
  const toml::table* t = r.table(root, "", "evaluation", true);
  if (t == nullptr) return;
  r.unknown_keys(*t, "evaluation",
                 {"postures", "directions", "pulls_per_direction", "trials", "seeds", "report_seeds"});
  EvaluationSet& s = p.set;
  if (const toml::array* a = r.array(*t, "evaluation", "postures", true)) {
    for (const toml::node& n : *a) {
      auto name = n.value<std::string>();
      if (!name || !n.is_string()) {
        r.problem("evaluation.postures", render(*a), "postures must be strings");
        break;
      }
      if (std::find(s.postures.begin(), s.postures.end(), *name) != s.postures.end()) {
        r.problem("evaluation.postures", render(*a), "posture '" + *name + "' is repeated");
      }
      s.postures.push_back(*name);
    }
    if (a->empty()) r.problem("evaluation.postures", "[]", "must list at least one posture");
  }
  if (const toml::array* a = r.array(*t, "evaluation", "directions", true)) {
    for (const toml::node& n : *a) {
      auto name = n.value<std::string>();
      auto d = name ? parse_pull_direction(*name) : std::nullopt;
      if (!d || !n.is_string()) {
        r.problem("evaluation.directions", render(*a), "directions are \"fo\", \"ba\", \"ri\", \"le\"");
        break;
      }
      if (std::find(s.directions.begin(), s.directions.end(), *d) != s.directions.end()) {
        r.problem("evaluation.directions", render(*a), "direction '" + *name + "' is repeated");
      }
      s.directions.push_back(*d);
    }
    if (a->empty()) r.problem("evaluation.directions", "[]", "must list at least one direction");
  }
  s.pulls_per_direction = positive_count(r, *t, "evaluation", "pulls_per_direction", 3, true);
  s.trials = positive_count(r, *t, "evaluation", "trials", 3, true);
  s.seeds = read_seeds(r, *t, "seeds");
  s.report_seeds = read_seeds(r, *t, "report_seeds");
  for (std::uint64_t seed : s.seeds) {
    if (std::find(s.report_seeds.begin(), s.report_seeds.end(), seed) != s.report_seeds.end()) {
      r.problem("evaluation.seeds", std::to_string(seed),
                "must differ from evaluation.report_seeds: a controller is reported on seeds it was not tuned on");
    }
  }
}

void read_objective(Reader& r, const toml::table& root, TuneProblem& p) {
  const toml::table* t = r.table(root, "", "objective", true);
  if (t == nullptr) return;
  r.unknown_keys(*t, "objective", {"kind", "cop_weights", "weighted"});
  ObjectiveSpec& o = p.objective;
  if (auto kind = r.string(*t, "objective", "kind", true)) {
    if (!parse_objective_kind(*kind, o.kind)) {
      r.problem("objective.kind", "\"" + *kind + "\"", "must be \"ue\", \"cop\" or \"weighted\"");
    }
  }
  auto weight = [&](const toml::table& w, const std::string& path, const char* key, double& out) {
    if (auto v = r.number(w, path, key, false)) {
      if (*v < 0.0) r.problem(Reader::join(path, key), render(*v), "a weight cannot be negative");
      else out = *v;
    }
  };
  if (const toml::table* w = r.table(*t, "objective", "cop_weights", false)) {
    r.unknown_keys(*w, "objective.cop_weights", {"ap", "ml"});
    weight(*w, "objective.cop_weights", "ap", o.cop_weight_ap);
    weight(*w, "objective.cop_weights", "ml", o.cop_weight_ml);
    if (o.cop_weight_ap + o.cop_weight_ml <= 0.0) {
      r.problem("objective.cop_weights", "{ap = 0, ml = 0}", "the weights must not both be 0");
    }
  }
  if (const toml::table* w = r.table(*t, "objective", "weighted", false)) {
    o.weighted_declared = true;
    r.unknown_keys(*w, "objective.weighted", {"ue", "cop"});
    weight(*w, "objective.weighted", "ue", o.weighted_ue);
    weight(*w, "objective.weighted", "cop", o.weighted_cop);
    if (o.weighted_ue + o.weighted_cop <= 0.0) {
      r.problem("objective.weighted", "{ue = 0, cop = 0}", "the weights must not both be 0");
    }
  } else if (o.kind == ObjectiveKind::weighted) {
    r.problem("objective.weighted", "(missing)", "kind = \"weighted\" needs its declared sum {ue = w1, cop = w2}");
  }
}

void read_algorithm(Reader& r, const toml::table& root, TuneProblem& p) {
  const toml::table* t = r.table(root, "", "algorithm", true);
  if (t == nullptr) return;
  r.unknown_keys(*t, "algorithm", {"name", "population", "budget"});
  AlgorithmSpec& a = p.algorithm;
  if (auto name = r.string(*t, "algorithm", "name", true)) {
    const auto& known = algorithm_names();
    if (std::find(known.begin(), known.end(), *name) == known.end()) {
      r.problem("algorithm.name", "\"" + *name + "\"",
                "unknown algorithm (batch-evaluating pagmo 2.18 algorithms: pso_gen, gaco)");
    } else {
      a.name = *name;
    }
  }
  a.population = positive_count(r, *t, "algorithm", "population", a.population, true);
  if (a.population < kPopulationMin) {
    r.problem("algorithm.population", std::to_string(a.population), "must be at least 4");
  }
  if (auto b = r.integer(*t, "algorithm", "budget", true)) {
    if (*b < 1) r.problem("algorithm.budget", std::to_string(*b), "must be at least 1 evaluation");
    else if (static_cast<std::size_t>(*b) < a.population)
      r.problem("algorithm.budget", std::to_string(*b),
                "must be at least the population (" + std::to_string(a.population) + " evaluations)");
    else a.budget = static_cast<std::size_t>(*b);
  }
}

}  // namespace

const std::vector<std::string>& cop_parameter_names() {
  static const std::vector<std::string> names{"ap.kp", "ap.kd", "ap.ki", "ap.n",
                                              "ml.kp", "ml.kd", "ml.ki", "ml.n"};
  return names;
}

const std::vector<std::string>& algorithm_names() {
  static const std::vector<std::string> names{"pso_gen", "gaco"};
  return names;
}

std::string to_string(ObjectiveKind k) {
  switch (k) {
    case ObjectiveKind::ue: return "ue";
    case ObjectiveKind::cop: return "cop";
    case ObjectiveKind::weighted: return "weighted";
  }
  return "?";
}

bool parse_objective_kind(const std::string& s, ObjectiveKind& out) {
  if (s == "ue") out = ObjectiveKind::ue;
  else if (s == "cop") out = ObjectiveKind::cop;
  else if (s == "weighted") out = ObjectiveKind::weighted;
  else return false;
  return true;
}

TuneProblem load_tune_problem(const std::filesystem::path& file) {
  Reader r(file.string());
  if (!std::filesystem::exists(file)) {
    r.problem("(file)", "(missing)", "no such problem file");
    r.throw_if_any();
  }
  toml::table root;
  try {
    root = toml::parse_file(file.string());
  } catch (const toml::parse_error& e) {
    std::ostringstream where;
    where << "line " << e.source().begin.line;
    r.problem(where.str(), "", std::string("not valid TOML: ") + std::string(e.description()));
    r.throw_if_any();
  }
  TuneProblem p;
  p.source_file = file;
  r.unknown_keys(root, "", {"parameters", "evaluation", "objective", "algorithm"});
  read_parameters(r, root, p);
  read_evaluation(r, root, p);
  read_objective(r, root, p);
  read_algorithm(r, root, p);
  r.throw_if_any();
  return p;
}

void check_against_profile(const TuneProblem& problem, const config::Profile& profile) {
  std::vector<config::ConfigProblem> problems;
  for (const std::string& name : problem.set.postures) {
    if (profile.find_posture(name) == nullptr) {
      problems.push_back({problem.source_file.string(), "evaluation.postures", "\"" + name + "\"",
                          "is not a posture of subject " + profile.subject.name});
    }
  }
  if (!problems.empty()) throw config::ConfigError(problems);
}

}  // namespace stance::design
