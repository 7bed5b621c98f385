#include "design/identify/delay_search.hpp"

#include <algorithm>
#include <cmath>

namespace stance::design::identify {

FitOutcome fit(ResidualModel& model, const ParameterChoice& choice, const FitOptions& options) {
  FitOutcome out;
  const std::vector<FitParameter>& params = choice.parameters;
  std::vector<double> x(params.size(), 1.0);
  for (std::size_t k = 0; k < params.size(); ++k) {
    x[k] = std::clamp(1.0, params[k].bound.lower / params[k].initial, params[k].bound.upper / params[k].initial);
  }
  if (!choice.fit_delay) {
    out.cost = least_squares(model, params, x, options.max_iterations, options.relative_step,
                             out.iterations, &out.termination);
    out.x = x;
    out.delay_s = model.delay();
    return out;
  }
  // Delays in whole physics steps.
  const double q = options.physics_step_s;
  const long lo = std::lround(std::ceil(choice.delay_bound.lower / q - 1e-9));
  const long hi = std::lround(std::floor(choice.delay_bound.upper / q + 1e-9));
  const auto steps = [&](double s) { return std::max(1L, std::lround(s / q)); };
  // The best delay of from..to (every `step`), the others held at x.
  const auto held_scan = [&](long from, long to, long step) {
    long best = -1;
    double best_cost = INFINITY;
    for (long k = std::max(from, lo); k <= std::min(to, hi); k += step) {
      model.set_delay(static_cast<double>(k) * q);
      const double c = cost_at(model, x);
      if (c < best_cost) {
        best_cost = c;
        best = k;
      }
    }
    return best;
  };

  // The others first at the subject's own delay, so that the coarse scan holds plausible
  // values (with the subject's defaults held, a far delay can look best and lead the least
  // squares to a wrong basin: a delayed stiffness traded for an intrinsic one).
  model.set_delay(std::clamp(static_cast<double>(std::lround(model.initial_delay() / q)), static_cast<double>(lo),
                             static_cast<double>(hi)) * q);
  least_squares(model, params, x, options.search_iterations, options.relative_step, out.iterations);
  long d = held_scan(lo, hi, steps(options.coarse_delay_step_s));
  const long half = steps(options.local_delay_half_width_s);
  for (int round = 0; round < options.search_rounds; ++round) {
    model.set_delay(static_cast<double>(d) * q);
    least_squares(model, params, x, options.search_iterations, options.relative_step, out.iterations);
    long next = held_scan(d - half, d + half, steps(options.local_delay_step_s));
    next = held_scan(next - steps(options.local_delay_step_s) + 1, next + steps(options.local_delay_step_s) - 1, 1);
    if (next == d) break;
    d = next;
  }
  model.set_delay(static_cast<double>(d) * q);
  out.cost = least_squares(model, params, x, options.max_iterations, options.relative_step,
                           out.iterations, &out.termination);
  out.x = x;
  out.delay_s = static_cast<double>(d) * q;
  out.delay_fitted = true;
  out.delay_profile.push_back({out.delay_s, out.cost, true});
  return out;
}

}  // namespace stance::design::identify
