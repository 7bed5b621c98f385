#include "design/cop_objective.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <memory>
#include <stdexcept>

#include "app/sim_session.hpp"
#include "app/trial_runner.hpp"

namespace stance::design {

namespace {

bool is_ap_direction(PullDirection d) { return d == PullDirection::fo || d == PullDirection::ba; }

app::ProtocolResult run_set(const config::Profile& profile, const EvaluationSet& set,
                            protocol::Condition condition, sim::SubjectModel model) {
  app::ProtocolResult all;
  for (const protocol::ProtocolPlan& plan : evaluation_plans(profile, set, condition)) {
    const app::SessionFactory factory = [&](protocol::Condition c, std::uint64_t seed) {
      sim::SimOptions sim_options;
      sim_options.seed = seed;
      sim_options.model = model;
      app::LoopOptions loop_options;
      loop_options.stimulation = c == protocol::Condition::feedback
                                     ? app::StimulationMode::feedback
                                     : app::StimulationMode::baseline;
      return std::make_unique<app::SimSession>(profile, sim_options, loop_options);
    };
    app::ProtocolResult r = app::run_protocol(profile, plan, factory);
    all.record.cycles.insert(all.record.cycles.end(), r.record.cycles.begin(), r.record.cycles.end());
    all.record.unsettled.insert(all.record.unsettled.end(), r.record.unsettled.begin(),
                                r.record.unsettled.end());
    all.trials.insert(all.trials.end(), r.trials.begin(), r.trials.end());
    all.simulated_s += r.simulated_s;
  }
  return all;
}

}  // namespace

std::vector<protocol::ProtocolPlan> evaluation_plans(const config::Profile& profile,
                                                     const EvaluationSet& set,
                                                     protocol::Condition condition) {
  protocol::PlanOptions options;
  options.postures = set.postures;
  options.trials_per_condition = set.trials;
  options.pulls_per_direction = set.pulls_per_direction;
  options.shuffle_condition_order = false;
  std::vector<protocol::ProtocolPlan> plans;
  for (std::uint64_t seed : set.seeds) {
    protocol::ProtocolPlan full = protocol::make_plan(profile.pulls, seed, options);
    protocol::ProtocolPlan half;
    half.seed = full.seed;
    half.options = full.options;
    for (protocol::PlannedTrial& trial : full.trials) {
      if (trial.condition != condition) continue;
      // Keep the seed's shuffled order of the set's directions; renumber the positions.
      std::vector<protocol::PlannedPull> kept;
      for (const protocol::PlannedPull& p : trial.pulls) {
        if (std::find(set.directions.begin(), set.directions.end(), p.direction) == set.directions.end()) continue;
        protocol::PlannedPull q = p;
        q.index_in_trial = kept.size();
        q.onset_from_trial_start = options.first_onset + static_cast<Nanos>(kept.size()) * options.spacing;
        kept.push_back(q);
      }
      trial.pulls = std::move(kept);
      half.trials.push_back(std::move(trial));
    }
    plans.push_back(std::move(half));
  }
  return plans;
}

QuietBaseline measure_baseline(const config::Profile& profile, const EvaluationSet& set,
                               sim::SubjectModel model) {
  const app::ProtocolResult r = run_set(profile, set, protocol::Condition::baseline, model);
  for (const app::TrialQuiet& t : r.trials) {
    if (t.fell) {
      throw std::runtime_error(fmt::format(
          "subject {} falls at baseline in posture '{}' (trial {}) on the evaluation set: it "
          "cannot stand there open loop, so no controller can be judged against it",
          profile.subject.name, t.posture, t.trial + 1));
    }
  }
  if (!r.record.unsettled.empty()) {
    const protocol::UnsettledPull& u = r.record.unsettled.front();
    throw std::runtime_error(fmt::format(
        "subject {} does not stand quietly at baseline in posture '{}' on the evaluation set: "
        "{} pull(s) unsettled, the first ({} in trial {}): {}",
        profile.subject.name, u.posture, r.record.unsettled.size(), to_string(u.direction),
        u.trial + 1, u.reason));
  }
  QuietBaseline b;
  b.model = model;
  std::map<std::string, std::size_t> counts;
  for (const app::TrialQuiet& t : r.trials) {
    b.quiet_cop_rms_mm[t.posture] += t.quiet_cop_rms_mm;
    ++counts[t.posture];
  }
  for (auto& [posture, sum] : b.quiet_cop_rms_mm) sum /= static_cast<double>(counts[posture]);
  return b;
}

config::Profile with_parameters(const config::Profile& profile,
                                const std::vector<SearchedParameter>& parameters,
                                const std::vector<double>& x) {
  if (x.size() != parameters.size()) {
    throw std::invalid_argument(fmt::format("decision vector has {} values for {} parameters",
                                            x.size(), parameters.size()));
  }
  config::Profile p = profile;
  for (std::size_t i = 0; i < parameters.size(); ++i) {
    const std::string& name = parameters[i].name;
    config::PidGains& g = name.rfind("ap.", 0) == 0 ? p.gains_ap : p.gains_ml;
    const std::string gain = name.substr(3);
    if (gain == "kp") g.kp = x[i];
    else if (gain == "kd") g.kd = x[i];
    else if (gain == "ki") g.ki = x[i];
    else if (gain == "n") g.n = x[i];
    else throw std::invalid_argument("unknown parameter " + name);
  }
  return p;
}

Evaluation evaluate_candidate(const config::Profile& candidate, const EvaluationSet& set,
                              const ObjectiveSpec& objective, const QuietBaseline& baseline) {
  const app::ProtocolResult r =
      run_set(candidate, set, protocol::Condition::feedback, baseline.model);
  Evaluation e;
  double ue_sum = 0.0, cop_sum = 0.0, cop_weight = 0.0;
  for (const protocol::CycleRecord& c : r.record.cycles) {
    ++e.cycles;
    ue_sum += c.measures.max_ue_force_norm;
    const double w = is_ap_direction(c.direction) ? objective.cop_weight_ap : objective.cop_weight_ml;
    cop_sum += w * c.measures.rmsd_cop_mm;
    cop_weight += w;
  }
  for (const app::TrialQuiet& t : r.trials) {
    if (t.fell) ++e.falls;
    const auto it = baseline.quiet_cop_rms_mm.find(t.posture);
    if (it != baseline.quiet_cop_rms_mm.end() && t.quiet_cop_rms_mm > 2.0 * it->second) ++e.noisy_trials;
  }
  e.unsettled = r.record.unsettled.size();
  if (e.cycles > 0) e.ue = ue_sum / static_cast<double>(e.cycles);
  if (cop_weight > 0.0) e.cop = cop_sum / cop_weight;
  switch (objective.kind) {
    case ObjectiveKind::ue: e.objective = e.ue; break;
    case ObjectiveKind::cop: e.objective = e.cop; break;
    case ObjectiveKind::weighted:
      e.objective = objective.weighted_ue * e.ue + objective.weighted_cop * e.cop;
      break;
  }
  const bool has_weighted_cycles = objective.kind == ObjectiveKind::ue || cop_weight > 0.0;
  e.feasible = e.falls == 0 && e.unsettled == 0 && e.noisy_trials == 0 && e.cycles > 0 &&
               has_weighted_cycles && e.objective < kInfeasiblePenalty;
  e.fitness = e.feasible ? e.objective
                         : kInfeasiblePenalty + static_cast<double>(e.falls * 100 + e.unsettled + e.noisy_trials);
  return e;
}

}  // namespace stance::design
