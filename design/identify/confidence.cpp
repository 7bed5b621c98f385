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

}  // namespace

std::vector<ParameterEstimate> confidence_intervals(ResidualModel& model, const ParameterChoice& choice,
                                                    FitOutcome& fit, const FitOptions& options) {
  const std::size_t p = choice.parameters.size();
  const double m = static_cast<double>(model.residual_count());
  const double dof = std::max(1.0, m - static_cast<double>(p) - (fit.delay_fitted ? 1.0 : 0.0));
  std::vector<ParameterEstimate> out;

  if (fit.delay_fitted) {
    const double q = options.physics_step_s;
    ParameterEstimate e;
    e.name = "upper_extremity.delay_s";
    e.initial = model.initial_delay();
    // Walk out from the optimum one step at a time with the others held (one replay each);
    // where the cost crosses the threshold, refit the others there: if that brings it back
    // under, the walk goes on from the refitted values (the profile, not the conditional
    // cost, decides the interval); if it brings it below the optimum, the search had stopped
    // short and that delay becomes the optimum. Past 50 % of the estimate, or after
    // kMaxWalkRefits refits, the delay is undetermined.
    constexpr int kMaxWalkRefits = 8;
    bool adopted = false;
    const auto walk = [&](double direction, double bound, bool& open) {
      std::vector<double> x = fit.x;
      double edge = fit.delay_s;
      open = true;
      int refits = 0;
      for (double d = fit.delay_s + direction * q;
           direction * (bound - d) >= -1e-12 && std::abs(d - fit.delay_s) <= kMaxRelativeHalfWidth * fit.delay_s + 1e-12;
           d += direction * q) {
        const double threshold = fit.cost + 0.5 * kChi2One95 * (2.0 * fit.cost / dof);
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
          adopted = true;
        } else if (c > threshold) {
          open = false;
          break;
        }
        x = refitted;
      }
      return edge;
    };
    bool open_low = true, open_high = true;
    e.upper_95 = walk(+1.0, choice.delay_bound.upper, open_high);
    e.lower_95 = walk(-1.0, choice.delay_bound.lower, open_low);
    model.set_delay(fit.delay_s);
    if (adopted) {
      fit.cost = least_squares(model, choice.parameters, fit.x, options.max_iterations,
                               options.relative_step, fit.iterations, &fit.termination);
    }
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
    const double sigma2 = 2.0 * fit.cost / dof;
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
      judge(e);
      out.push_back(e);
    }
  }
  return out;
}

}  // namespace stance::design::identify
