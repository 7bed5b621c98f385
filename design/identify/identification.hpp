#pragma once
// One identification, from a recording analysed (recorded_session.hpp) to the fitted values,
// their confidence intervals and the fit errors: what the command prints and writes.
#include <cstdint>
#include <string>
#include <vector>

#include "config/profile.hpp"
#include "design/identify/confidence.hpp"
#include "design/identify/fit_parameters.hpp"
#include "design/identify/delay_search.hpp"
#include "design/identify/recorded_session.hpp"
#include "design/identify/replay.hpp"
#include "design/identify/residuals.hpp"

namespace stance::design::identify {

struct Identification {
  ParameterChoice choice;
  std::vector<ParameterEstimate> estimates;   // delay first when fitted
  std::vector<SignalError> initial_errors;    // with the subject's own values
  std::vector<SignalError> fitted_errors;
  FitOutcome fit;
  std::uint64_t simulations = 0;
  double seconds = 0.0;  // wall time of the whole identification
  // The subject with the determined parameters fitted and the undetermined ones as they were.
  config::Profile fitted;
  const ParameterEstimate* find(const std::string& name) const;
};

// Throws IdentifyError when there is nothing to fit.
Identification identify(const RecordedSession& session, const config::Profile& subject,
                        const FitSelection& selection, const config::ModelBounds& bounds,
                        const ReplayOptions& replay_options = {}, const FitOptions& fit_options = {});

}  // namespace stance::design::identify
