#include "design/identify/confidence.hpp"

#include "design/identify/replay_cost.hpp"

#include <Eigen/Dense>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace stance::design::identify {

namespace {

constexpr double kZ95 = 1.959963984540054;
constexpr double kChi2One95 = 3.841458820694124;

Eigen::MatrixXd jacobian_at(ResidualModel& model, const std::vector<FitParameter>& parameters,
                            std::vector<double> x, double relative_step) {
  ReplayCost cost(model, parameters, relative_step);
  const Eigen::Index m = static_cast<Eigen::Index>(model.residual_count());
  const Eigen::Index p = static_cast<Eigen::Index>(x.size());
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> j(m, p);
  Eigen::VectorXd r(m);
  const double* params[] = {x.data()};
  double* jacobians[] = {j.data()};
  cost.Evaluate(params, r.data(), jacobians);
  return j;
}

void judge(ParameterEstimate& e) {
  const double half = 0.5 * (e.upper_95 - e.lower_95);
  if (!std::isfinite(half)) {
    e.determined = false;
    if (e.why_not.empty()) e.why_not = "the recording does not constrain it (J^T J rank deficient)";
  } else if (half > kMaxRelativeHalfWidth * std::abs(e.estimate)) {
    e.determined = false;
    e.why_not = fmt::format("95 % CI half-width {:.3g} is over {:.0f} % of the estimate", half,
                            100.0 * kMaxRelativeHalfWidth);
  } else {
    e.determined = true;
  }
}

// How much the residuals' correlation from tick to tick inflates the variance of the
// estimates: the residuals are samples of continuous signals, so far fewer of them are
// independent than there are rows. Per signal, the AR(1) effective sample size factor
// (1 + rho) / (1 - rho) from the lag-1 autocorrelation rho (Bretherton et al. 1999, J Climate
// 12:1990, eq 31), weighted by the signal's share of the squared residuals since the pooled
// sigma^2 is dominated by the largest residuals. rho is held to [0, 0.99].
double variance_inflation(ResidualModel& model, const std::vector<double>& x) {
  std::vector<double> r(model.residual_count());
  model.evaluate(x.data(), r.data());
  const std::size_t rows = r.size() / kSignalCount;
  double weighted = 0.0, total = 0.0;
  for (std::size_t s = 0; s < kSignalCount; ++s) {
    const double* v = r.data() + s * rows;
    double mean = 0.0;
    for (std::size_t k = 0; k < rows; ++k) mean += v[k];
    mean /= static_cast<double>(std::max<std::size_t>(1, rows));
    double ss = 0.0, lag = 0.0;
    for (std::size_t k = 0; k < rows; ++k) {
      ss += (v[k] - mean) * (v[k] - mean);
      if (k + 1 < rows) lag += (v[k] - mean) * (v[k + 1] - mean);
    }
    if (!(ss > 0.0)) continue;
    const double rho = std::clamp(lag / ss, 0.0, 0.99);
    weighted += ss * (1.0 + rho) / (1.0 - rho);
    total += ss;
  }
  return total > 0.0 ? weighted / total : 1.0;
}

}  // namespace

std::vector<ParameterEstimate> confidence_intervals(ResidualModel& model, const ParameterChoice& choice,
                                                    FitOutcome& fit, const FitOptions& options) {
  const std::size_t p = choice.parameters.size();
  const double m = static_cast<double>(model.residual_count());
  const double dof = std::max(1.0, m - static_cast<double>(p) - (fit.delay_fitted ? 1.0 : 0.0));
  std::vector<ParameterEstimate> out;
  // sigma^2 per independent residual: the fit's mean square, inflated for the correlation.
  const double inflation = variance_inflation(model, fit.x);
  // Never below the instruments' own noise: a fit residual smaller than that (a noise-free
  // simulated recording) is the optimiser's convergence, not information about the subject.
  const auto sigma2_at = [&](double cost) {
    return std::max(2.0 * cost / dof * inflation, model.instrument_variance());
  };
  // The continuous parameters refitted at the delay interval's two ends (the profile over
  // the delay): a parameter that trades against the delay is uncertain by as much.
  struct DelayEdge {
    double delay_s = 0.0;
    std::vector<double> x;
  };
  std::vector<DelayEdge> delay_edges;

  if (fit.delay_fitted) {
    const double q = options.physics_step_s;
    ParameterEstimate e;
    e.name = "upper_extremity.delay_s";
    e.initial = model.initial_delay();
    // Walk out from the optimum one step at a time with the others held (one replay each);
    // where the cost crosses the threshold, refit the others there: if that brings it back
    // under, the walk goes on from the refitted values (the profile, not the conditional
    // cost, decides the interval); if it brings it below the optimum, the search had stopped
    // short and that delay becomes the optimum (and the walk's refit budget starts again
    // there: it had been spent on the search, not on the interval). Past 50 % of the
    // estimate, or after kMaxWalkRefits refits past the optimum, the delay is undetermined.
    // An optimum adopted on one side makes the other side's edge stale: both sides are
    // walked again (at most kMaxWalkRounds times).
    constexpr int kMaxWalkRefits = 8;
    constexpr int kMaxWalkRounds = 3;
    bool adopted = false;
    bool adopted_in_walk = false;
    std::vector<double> walked;  // the others where the last walk left them
    const auto walk = [&](double direction, double bound, bool& open) {
      std::vector<double> x = fit.x;
      double edge = fit.delay_s;
      open = true;
      int refits = 0;
      for (double d = fit.delay_s + direction * q;
           direction * (bound - d) >= -1e-12 && std::abs(d - fit.delay_s) <= kMaxRelativeHalfWidth * fit.delay_s + 1e-12;
           d += direction * q) {
        const double threshold = fit.cost + 0.5 * kChi2One95 * sigma2_at(fit.cost);
        edge = d;
        model.set_delay(d);
        double c = cost_at(model, x);
        fit.delay_profile.push_back({d, c, false});
        if (c <= threshold) continue;
        if (++refits > kMaxWalkRefits) break;
        std::vector<double> refitted = x;
        c = least_squares(model, choice.parameters, refitted, options.search_iterations,
                          options.relative_step, fit.iterations, nullptr, Differences::forward);
        fit.delay_profile.push_back({d, c, true});
        if (c < fit.cost) {
          fit.cost = c;
          fit.delay_s = d;
          fit.x = refitted;
          adopted = adopted_in_walk = true;
          refits = 0;
        } else if (c > threshold) {
          open = false;
          break;
        }
        x = refitted;
      }
      walked = x;
      return edge;
    };
    bool open_low = true, open_high = true;
    std::vector<double> high_x, low_x;
    for (int round = 0; round < kMaxWalkRounds; ++round) {
      adopted_in_walk = false;
      e.upper_95 = walk(+1.0, choice.delay_bound.upper, open_high);
      high_x = walked;
      // An optimum the upper walk adopted is where the lower walk starts: only the lower
      // walk's adoption leaves the upper edge stale.
      adopted_in_walk = false;
      e.lower_95 = walk(-1.0, choice.delay_bound.lower, open_low);
      low_x = walked;
      if (!adopted_in_walk) break;
    }
    model.set_delay(fit.delay_s);
    if (adopted) {
      fit.cost = least_squares(model, choice.parameters, fit.x, options.max_iterations,
                               options.relative_step, fit.iterations, &fit.termination);
    }
    // Refit the others at each end of the delay interval, from where the walk left them.
    for (auto [edge, x] : {std::pair{e.lower_95, low_x}, std::pair{e.upper_95, high_x}}) {
      if (std::abs(edge - fit.delay_s) < 0.5 * q || choice.parameters.empty()) continue;
      model.set_delay(edge);
      least_squares(model, choice.parameters, x, 2 * options.search_iterations, options.relative_step,
                    fit.iterations, nullptr, Differences::forward);
      delay_edges.push_back({edge, x});
    }
    model.set_delay(fit.delay_s);
    e.estimate = fit.delay_s;
    std::sort(fit.delay_profile.begin(), fit.delay_profile.end(),
              [](const DelayPoint& a, const DelayPoint& b) { return a.delay_s < b.delay_s; });
    judge(e);
    if (open_low || open_high) {
      e.determined = false;
      e.why_not = fmt::format(
          "the cost over delay stays within the 95 % threshold {} (to the bound, 50 % of the estimate or {} refits)",
          open_low ? "below" : "above", kMaxWalkRefits);
    }
    out.push_back(e);
  }

  if (p > 0) {
    const Eigen::MatrixXd j = jacobian_at(model, choice.parameters, fit.x, options.relative_step);
    const Eigen::MatrixXd jtj = j.transpose() * j;
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(jtj);
    const Eigen::VectorXd lambda = eig.eigenvalues();
    const double lmax = lambda.maxCoeff();
    // Directions with eigenvalues below 1e-10 of the largest are not seen by the recording.
    Eigen::MatrixXd inv = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(p), static_cast<Eigen::Index>(p));
    std::vector<bool> blind(p, false);
    for (Eigen::Index k = 0; k < lambda.size(); ++k) {
      const Eigen::VectorXd v = eig.eigenvectors().col(k);
      if (lambda[k] > 1e-10 * lmax && lambda[k] > 0.0) {
        inv += v * v.transpose() / lambda[k];
      } else {
        for (std::size_t i = 0; i < p; ++i) {
          if (std::abs(v[static_cast<Eigen::Index>(i)]) > 0.1) blind[i] = true;
        }
      }
    }
    const double sigma2 = sigma2_at(fit.cost);
    for (std::size_t i = 0; i < p; ++i) {
      const FitParameter& fp = choice.parameters[i];
      ParameterEstimate e;
      e.name = fp.name;
      e.initial = fp.initial;
      e.estimate = fit.x[i] * fp.initial;
      const double sd = std::sqrt(sigma2 * inv(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(i))) * fp.initial;
      if (blind[i] || !(lmax > 0.0)) {
        e.lower_95 = -INFINITY;
        e.upper_95 = INFINITY;
      } else {
        e.lower_95 = e.estimate - kZ95 * sd;
        e.upper_95 = e.estimate + kZ95 * sd;
      }
      // The union with its values along the delay's profile.
      std::string traded;
      for (const DelayEdge& edge : delay_edges) {
        const double v = edge.x[i] * fp.initial;
        e.lower_95 = std::min(e.lower_95, v);
        e.upper_95 = std::max(e.upper_95, v);
        traded += fmt::format("{}{:.4g} at delay {:.3f} s", traded.empty() ? "" : ", ", v, edge.delay_s);
      }
      judge(e);
      if (!e.determined && !delay_edges.empty() && std::isfinite(e.upper_95 - e.lower_95)) {
        e.why_not += " (it trades against the UE delay: " + traded + ")";
      }
      out.push_back(e);
    }
  }
  return out;
}

}  // namespace stance::design::identify
