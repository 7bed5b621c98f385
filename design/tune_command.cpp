#include "design/tune_command.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <sstream>

#include "app/model_option.hpp"
#include "config/load.hpp"
#include "config/model_bounds.hpp"
#include "config/write_profile.hpp"
#include "design/file_digest.hpp"
#include "design/provenance_text.hpp"
#include "design/tune_checkpoint.hpp"
#include "design/tune_evolution.hpp"

namespace stance::design {

namespace {

MpiHooks& mpi_hooks() {
  static MpiHooks hooks;
  return hooks;
}

std::atomic<bool> g_stop{false};
extern "C" void on_sigint(int) { g_stop.store(true); }

std::string number_text(double v) { return fmt::format("{}", v); }  // shortest round-trip

std::string duration_text(double s) {
  if (!(s >= 0) || s > 1e7) return "?";
  const long v = static_cast<long>(s + 0.5);
  return v >= 3600 ? fmt::format("{}h{:02}m", v / 3600, v / 60 % 60)
                   : fmt::format("{}m{:02}s", v / 60, v % 60);
}

std::string convergence_csv(const std::vector<SearchedParameter>& params, const EvaluationLog& log) {
  std::string out = "evaluation";
  for (const SearchedParameter& p : params) {
    out += ',';
    out += p.name;
  }
  out += ",objective,feasible\n";
  for (std::size_t i = 0; i < log.f.size(); ++i) {
    out += std::to_string(i + 1);
    for (double v : log.x[i]) {
      out += ',';
      out += number_text(v);
    }
    out += ',';
    out += number_text(log.f[i]);
    out += is_feasible(log.f[i]) ? ",true\n" : ",false\n";
  }
  return out;
}

}  // namespace

void set_mpi_hooks(MpiHooks hooks) { mpi_hooks() = std::move(hooks); }

PreparedTune prepare_tune(const TuneCommandOptions& o) {
  TuneProblem problem = load_tune_problem(o.problem_file);
  if (!o.objective.empty()) {
    if (!parse_objective_kind(o.objective, problem.objective.kind)) {
      throw std::invalid_argument("--objective " + o.objective + ": must be ue, cop or weighted");
    }
    if (problem.objective.kind == ObjectiveKind::weighted && !problem.objective.weighted_declared) {
      throw std::invalid_argument("--objective weighted: " + o.problem_file +
                                  " declares no [objective.weighted] sum {ue = w1, cop = w2}");
    }
  }
  if (o.budget) {
    if (*o.budget == 0) throw std::invalid_argument("--budget 0: must be at least 1 evaluation");
    if (*o.budget < problem.algorithm.population) {
      throw std::invalid_argument(fmt::format(
          "--budget {}: must be at least the population ({} evaluations, {} algorithm.population)",
          *o.budget, problem.algorithm.population, o.problem_file));
    }
    problem.algorithm.budget = *o.budget;
  }
  config::Profile profile = config::load_profile_by_name(o.subject, o.limits_file);
  if (o.arms != "profile") {
    const config::ModelBounds bounds = config::load_model_bounds(
        config::resolve_model_bounds_path(config::resolve_profile_path(o.subject)));
    if (o.arms == "stiffest") profile.upper_extremity = bounds.stiffest_upper_extremity();
    else if (o.arms == "compliant") profile.upper_extremity = bounds.most_compliant_upper_extremity();
    else throw std::invalid_argument("--arms " + o.arms + ": must be profile, stiffest or compliant");
  }
  check_against_profile(problem, profile);

  PreparedTune t;
  t.problem_sha256 = sha256_of_file(o.problem_file);
  auto context = std::make_shared<CopTuningContext>();
  context->profile = profile;
  context->problem = problem;
  context->baseline = measure_baseline(profile, problem.set, o.model);
  t.context = context;
  t.problem = pagmo::problem(CopTuningProblem(context));
  t.identity = fmt::format(
      "problem sha256 {}; subject {} (sha256 {}); arms {}; objective {}; seed {}; {} x {}",
      t.problem_sha256, profile.subject.name, sha256_of_file(profile.source_file), o.arms,
      to_string(problem.objective.kind), o.seed, problem.algorithm.name,
      problem.algorithm.population);
  // Another subject model is another tune. Rung 1's identity keeps the text it had before
  // --model existed, so a checkpoint written then (every one of them rung 1's) still resumes.
  if (o.model != sim::SubjectModel::two_plane) {
    t.identity += fmt::format("; model {}", sim::to_string(o.model));
  }
  return t;
}

int run_tune_command(const TuneCommandOptions& o, const std::string& command_line) {
  const MpiHooks& hooks = mpi_hooks();
  const bool mpi_available = hooks.ranks && hooks.is_worker && hooks.rank0_bfe && hooks.serve;
  const bool use_mpi = o.bfe == "mpi" || (o.bfe == "auto" && mpi_available && hooks.ranks() > 1);
  if (use_mpi && !mpi_available) {
    std::fprintf(stderr, "tune refused: --bfe mpi, but this stance-design was built without design/mpi\n");
    return 2;
  }
  const bool worker = use_mpi && hooks.is_worker();
  const std::filesystem::path out_dir = std::filesystem::absolute(o.out).parent_path();
  if (!worker && !std::filesystem::is_directory(out_dir)) {
    std::fprintf(stderr, "tune refused; nothing was written: --out %s: directory %s does not exist\n",
                 o.out.c_str(), out_dir.string().c_str());
    return 2;
  }
  // From here a SIGINT stops the search at the next evaluation (the baseline run finishes).
  g_stop.store(false);
  auto previous = std::signal(SIGINT, on_sigint);
  struct RestoreSignal {
    void (*handler)(int);
    ~RestoreSignal() { std::signal(SIGINT, handler); }
  } restore{previous};
  PreparedTune tune;
  try {
    tune = prepare_tune(o);
  } catch (const config::ConfigError& e) {
    std::fprintf(stderr, "tune refused; nothing was written:\n%s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "tune refused; nothing was written: %s\n", e.what());
    return 2;
  }
  if (worker) {
    hooks.serve(tune.problem);  // evaluates rank 0's shares until released; writes nothing
    return 0;
  }
  const TuneProblem& problem = tune.context->problem;

  pagmo::bfe bfe;
  if (use_mpi) {
    bfe = hooks.rank0_bfe();
  } else {
    bfe = pagmo::bfe(ThreadPoolBfe(o.threads, &g_stop));
  }

  const bool tty = isatty(fileno(stderr)) != 0;
  auto start = std::chrono::steady_clock::now();
  std::size_t first_evaluations = 0;
  bool first_report = true;
  EvolutionOptions eo;
  eo.algorithm = problem.algorithm.name;
  eo.population = problem.algorithm.population;
  eo.budget = problem.algorithm.budget;
  eo.seed = o.seed;
  eo.checkpoint = o.checkpoint;
  eo.identity = tune.identity;
  eo.stop = &g_stop;
  eo.progress = [&](const EvolutionProgress& p) {
    if (first_report) {  // the rate counts from the first generation (the baseline run and a
      // resumed run's replay are not evaluations of this run's search)
      first_evaluations = p.evaluations;
      start = std::chrono::steady_clock::now();
      first_report = false;
    }
    if (!tty) return;
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double rate = wall > 0 ? static_cast<double>(p.evaluations - first_evaluations) / wall : 0.0;
    const double left = rate > 0 ? static_cast<double>(p.budget - p.evaluations) / rate : -1.0;
    std::fprintf(stderr, "\r%zu/%zu evaluations, best %.6g%s, %.2f eval/s, %s left   ",
                 p.evaluations, p.budget, p.best, is_feasible(p.best) ? "" : " (infeasible)", rate,
                 left < 0 ? "?" : duration_text(left).c_str());
    std::fflush(stderr);
  };

  EvolutionResult result;
  try {
    result = evolve(tune.problem, bfe, eo);
  } catch (const std::runtime_error& e) {
    std::fprintf(stderr, "tune refused; nothing was written: %s\n", e.what());
    return 2;
  }
  if (tty) std::fprintf(stderr, "\n");
  if (result.interrupted) {
    std::fprintf(stderr,
                 "interrupted: no result written; %s\n",
                 o.checkpoint.empty()
                     ? "no --checkpoint was given, so the search is lost"
                     : fmt::format("checkpoint {} holds generation {}; rerun the same command to resume",
                                   o.checkpoint, result.generations).c_str());
    return 130;
  }
  const std::size_t evaluations = result.log.f.size();
  const double best_f = result.log.f[result.best_index];
  const pagmo::vector_double& best_x = result.log.x[result.best_index];
  if (!o.convergence.empty()) {
    write_file_atomically(o.convergence, convergence_csv(problem.parameters, result.log));
  }
  if (!is_feasible(best_f)) {
    std::fprintf(stderr, "no feasible candidate in %zu evaluations (every one fell, left a pull "
                         "unsettled or doubled the quiet CoP RMS); nothing written\n", evaluations);
    return 1;
  }
  const config::Profile& base = tune.context->profile;
  const config::Profile tuned = with_parameters(base, problem.parameters, best_x);
  const Evaluation best = CopTuningProblem(tune.context).evaluate(best_x);

  config::ProfileOverrides overrides;
  overrides.gains_ap = tuned.gains_ap;
  overrides.gains_ml = tuned.gains_ml;
  if (o.arms != "profile") overrides.upper_extremity = base.upper_extremity;
  config::Provenance prov;
  auto add = [&](const std::string& k, const std::string& v) { prov.entries.emplace_back(k, v); };
  std::string searched = "[";
  for (const SearchedParameter& p : problem.parameters) {
    if (searched.size() > 1) searched += ", ";
    searched += toml_string(p.name);
  }
  add("tool", toml_string("stance-design tune"));
  add("tuned", searched + "]");
  add("problem_file", toml_string(o.problem_file));
  add("problem_sha256", toml_string(tune.problem_sha256));
  add("objective", toml_string(to_string(problem.objective.kind)));
  add("objective_value", number_text(best_f));
  add("ue", number_text(best.ue));
  add("cop_rmsd_mm", number_text(best.cop));
  add("arms", toml_string(o.arms));
  add("model", toml_string(std::string(sim::to_string(o.model))));
  add("algorithm", toml_string(problem.algorithm.name));
  add("population", std::to_string(problem.algorithm.population));
  add("seed", std::to_string(o.seed));
  add("budget", std::to_string(problem.algorithm.budget));
  add("evaluations", std::to_string(evaluations));
  add("date", toml_string(utc_now_iso8601()));
  add("command_line", toml_string(command_line));
  config::write_profile(base, overrides, prov, o.out);

  std::printf("tuned %s on %s: %s = %.6g after %zu evaluations (%zu generations of %s)\n",
              base.subject.name.c_str(), o.problem_file.c_str(),
              to_string(problem.objective.kind).c_str(), best_f, evaluations, result.generations,
              problem.algorithm.name.c_str());
  for (std::size_t i = 0; i < problem.parameters.size(); ++i) {
    std::printf("  %s = %.6g\n", problem.parameters[i].name.c_str(), best_x[i]);
  }
  std::printf("wrote %s\n", o.out.c_str());
  return 0;
}

void register_tune_command(CLI::App& app, CommandContext& context) {
  auto o = std::make_shared<TuneCommandOptions>();
  auto budget = std::make_shared<std::size_t>(0);
  auto model = std::make_shared<std::optional<sim::SubjectModel>>();
  CLI::App* cmd = app.add_subcommand(
      "tune", "Tune the CoP controller's gains in simulation on a problem file (issue 12 §3)");
  cmd->add_option("--subject", o->subject, "Profile name (config/subjects/) or path")->required();
  cmd->add_option("--problem", o->problem_file, "Problem file (config/problems/)")->required();
  cmd->add_option("--out", o->out, "Tuned profile to write")->required();
  cmd->add_option("--objective", o->objective, "ue | cop | weighted (default: the problem file's)")
      ->check(CLI::IsMember({"ue", "cop", "weighted"}));
  cmd->add_option("--budget", *budget, "Evaluations, counting the initial population (default: the problem file's)");
  cmd->add_option("--seed", o->seed, "Seed of the search")->capture_default_str();
  cmd->add_option("--checkpoint", o->checkpoint, "Checkpoint file: written every generation, resumed from if present");
  cmd->add_option("--convergence", o->convergence, "CSV of every evaluation: parameters, objective, feasible");
  cmd->add_option("--threads", o->threads, "Evaluation threads (0: every hardware thread)")->capture_default_str();
  cmd->add_option("--bfe", o->bfe, "Batch evaluator: auto (mpi under mpirun with >1 rank, else thread), thread, mpi")
      ->check(CLI::IsMember({"auto", "thread", "mpi"}))->capture_default_str();
  cmd->add_option("--limits", o->limits_file, "Site limits file");
  cmd->add_option("--arms", o->arms,
                  "The subject's arm model: profile (as the profile has it), or the stiffest or "
                  "most compliant one config/model_bounds.toml allows; written into the result")
      ->check(CLI::IsMember({"profile", "stiffest", "compliant"}))->capture_default_str();
  app::add_model_option(*cmd, *model, "; every evaluation, the baseline's included");
  cmd->callback([o, budget, model, cmd, &context] {
    if (cmd->count("--budget") > 0) o->budget = *budget;
    o->model = model->value_or(sim::SubjectModel::two_plane);
    context.exit_code = run_tune_command(*o, context.command_line);
  });
}

}  // namespace stance::design
