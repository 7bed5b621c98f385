#include "design/identify/identification.hpp"

#include <chrono>

namespace stance::design::identify {

const ParameterEstimate* Identification::find(const std::string& name) const {
  for (const ParameterEstimate& e : estimates) {
    if (e.name == name) return &e;
  }
  return nullptr;
}

Identification identify(const RecordedSession& session, const config::Profile& subject,
                        const FitSelection& selection, const config::ModelBounds& bounds,
                        const ReplayOptions& replay_options, const FitOptions& fit_options) {
  const auto start = std::chrono::steady_clock::now();
  Identification id;
  id.choice = choose_parameters(selection, subject, session, bounds);
  if (id.choice.parameters.empty() && !id.choice.fit_delay) {
    std::string why = "nothing to fit:";
    for (const std::string& n : id.choice.notes) why += " " + n + ";";
    throw IdentifyError(why);
  }
  ResidualModel model(session, subject, id.choice.parameters, replay_options);
  const std::vector<double> ones(id.choice.parameters.size(), 1.0);
  id.initial_errors = model.errors(ones.data());
  id.fit = fit(model, id.choice, fit_options);
  id.estimates = confidence_intervals(model, id.choice, id.fit, fit_options);
  id.fitted_errors = model.errors(id.fit.x.data());

  // Only what the recording determines is written as fitted.
  id.fitted = subject;
  for (const ParameterEstimate& e : id.estimates) {
    if (!e.determined) continue;
    if (e.name == "upper_extremity.delay_s") {
      id.fitted.upper_extremity.delay_s = e.estimate;
      continue;
    }
    for (const FitParameter& p : id.choice.parameters) {
      if (p.name == e.name) apply_parameter(p, e.estimate, id.fitted);
    }
  }
  id.simulations = model.simulations();
  id.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return id;
}

}  // namespace stance::design::identify
