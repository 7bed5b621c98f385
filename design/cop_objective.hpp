#pragma once
// The tune objective for the CoP controller (issue 12 §3): the feedback half of seed 001's
// protocol (§2.6-2.9) on a problem's evaluation set, run with app::run_protocol against the
// simulated subject, reduced to one number per candidate gain set.
//   ue:       mean over the cycles of Table 4's "maximum resultant UE force change / pull
//             force" (seed 001 §2.5 minimised UE force);
//   cop:      weighted mean of the cycles' resultant CoP RMSD (§2.8 (c)), the cycles of AP
//             pulls (fo, ba) weighted by cop_weights.ap, of ML pulls (ri, le) by .ml;
//   weighted: the problem's declared sum ue_weight * ue + cop_weight * cop.
// A candidate is infeasible when the subject falls, a pull goes unsettled or unmeasured, or a
// trial's quiet CoP RMS exceeds twice the baseline's at that posture (baseline: the open-loop
// half of the same set, measured once per tune). Pagmo's algorithms are unconstrained, so an
// infeasible candidate gets kInfeasiblePenalty plus the count of what went wrong: worse than
// every feasible value, and still ordered (fewer failures rank better).
#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "config/profile.hpp"
#include "design/problem_file.hpp"
#include "protocol/plan.hpp"
#include "sim/subject.hpp"

namespace stance::design {

inline constexpr double kInfeasiblePenalty = 1.0e3;
inline bool is_feasible(double fitness) { return fitness < kInfeasiblePenalty; }

// The plans of the evaluation set for one controller condition, one per simulation seed: seed
// 001's protocol plan restricted to the set's postures, directions, pulls and trials.
std::vector<protocol::ProtocolPlan> evaluation_plans(const config::Profile& profile,
                                                     const EvaluationSet& set,
                                                     protocol::Condition condition);

struct QuietBaseline {
  std::map<std::string, double> quiet_cop_rms_mm;  // per posture, mean over its trials
  // The simulated subject it was measured on (--model): every candidate is run on the same
  // one, so a controller is never judged against another rung's baseline.
  sim::SubjectModel model = sim::SubjectModel::two_plane;
};

// Runs the baseline half of the set on the simulated subject `model`. Throws std::runtime_error naming what failed if the
// subject falls or a pull goes unsettled: a subject that cannot stand at baseline on the set
// cannot judge a controller (issue 12, "Bad input").
QuietBaseline measure_baseline(const config::Profile& profile, const EvaluationSet& set,
                               sim::SubjectModel model = sim::SubjectModel::two_plane);

struct Evaluation {
  double ue = 0.0;   // mean normalised max UE force change
  double cop = 0.0;  // weighted mean CoP RMSD, mm
  double objective = 0.0;
  std::size_t cycles = 0;
  std::size_t falls = 0;
  std::size_t unsettled = 0;
  std::size_t noisy_trials = 0;  // quiet CoP RMS above twice baseline's
  bool feasible = false;
  double fitness = 0.0;  // objective if feasible, else the penalty
};

// The profile's gains with the decision vector's values put in (names: cop_parameter_names).
config::Profile with_parameters(const config::Profile& profile,
                                const std::vector<SearchedParameter>& parameters,
                                const std::vector<double>& x);

// Runs the feedback half of the set on baseline.model's subject.
Evaluation evaluate_candidate(const config::Profile& candidate, const EvaluationSet& set,
                              const ObjectiveSpec& objective, const QuietBaseline& baseline);

}  // namespace stance::design
