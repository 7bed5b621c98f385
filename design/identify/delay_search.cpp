#include "design/identify/delay_search.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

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
  // The profile: the cost at a delay with the others refitted there, warm-started from the
  // nearest delay already refitted (continuation along the valley: a longer delay trades
  // delayed stiffness for intrinsic stiffness, so holding the others would stall).
  std::map<long, std::pair<double, std::vector<double>>> profile;
  const auto refit = [&](long k) {
    k = std::clamp(k, lo, hi);
    if (auto it = profile.find(k); it != profile.end()) return it->second.first;
    std::vector<double> start = x;
    long gap = -1;
    for (const auto& [pk, pv] : profile) {
      if (gap < 0 || std::labs(pk - k) < gap) {
        gap = std::labs(pk - k);
        start = pv.second;
      }
    }
    model.set_delay(static_cast<double>(k) * q);
    const double c = least_squares(model, params, start, options.search_iterations, options.relative_step,
                                   out.iterations, nullptr, Differences::forward);
    profile[k] = {c, start};
    return c;
  };
  const auto best = [&] {
    long b = profile.begin()->first;
    for (const auto& [k, v] : profile) {
      if (v.first < profile[b].first) b = k;
    }
    return b;
  };
  // 1. From the subject's delay outward on the coarse grid while the profile falls.
  const long d0 = std::clamp(std::lround(model.initial_delay() / q), lo, hi);
  const long coarse = steps(options.coarse_delay_step_s);
  refit(d0);
  for (const long dir : {+1L, -1L}) {
    double previous = profile[d0].first;
    for (long k = d0 + dir * coarse; k >= lo && k <= hi; k += dir * coarse) {
      const double c = refit(k);
      if (c > previous) break;
      previous = c;
    }
  }
  // 2. The vertex of the parabola through the best coarse point and its neighbours, refitted
  //    with its neighbours at a finer spacing, then that parabola's vertex once more: the
  //    profile is smooth on this scale (the valley of 1.), so two parabolic steps land within
  //    a step or two of its minimum for a handful of refits.
  const auto vertex = [&](long centre, long spacing) {
    const long l = std::max(centre - spacing, lo), r = std::min(centre + spacing, hi);
    if (l == centre || r == centre) return centre;
    const double fl = refit(l), fc = refit(centre), fr = refit(r);
    const double curvature = fl - 2.0 * fc + fr;
    if (!(curvature > 0.0)) return centre;
    const double offset = 0.5 * (fl - fr) / curvature;  // in units of `spacing`
    return std::clamp(centre + std::lround(offset * static_cast<double>(spacing)), l, r);
  };
  const long fine = std::max(1L, coarse / 5);
  long v = vertex(best(), coarse);
  refit(v);
  v = vertex(best(), fine);
  refit(v);
  const long d = best();
  x = profile[d].second;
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
