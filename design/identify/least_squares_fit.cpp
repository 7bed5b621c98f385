#include "design/identify/least_squares_fit.hpp"

#include <ceres/ceres.h>

#include "design/identify/replay_cost.hpp"

#include <algorithm>
#include <cmath>

namespace stance::design::identify {


double cost_at(ResidualModel& model, const std::vector<double>& x) {
  std::vector<double> r(model.residual_count());
  model.evaluate(x.data(), r.data());
  double ss = 0.0;
  for (double v : r) ss += v * v;
  return 0.5 * ss;
}

double least_squares(ResidualModel& model, const std::vector<FitParameter>& parameters,
                     std::vector<double>& x, int max_iterations, double relative_step,
                     int& iterations, std::string* termination, Differences differences) {
  if (x.empty()) return cost_at(model, x);
  auto* cost = new ReplayCost(model, parameters, relative_step, differences == Differences::central);
  ceres::Problem problem;
  problem.AddResidualBlock(cost, nullptr, x.data());
  for (std::size_t k = 0; k < parameters.size(); ++k) {
    const double scale = parameters[k].initial;
    problem.SetParameterLowerBound(x.data(), static_cast<int>(k), parameters[k].bound.lower / scale);
    problem.SetParameterUpperBound(x.data(), static_cast<int>(k), parameters[k].bound.upper / scale);
  }
  ceres::Solver::Options options;
  options.minimizer_type = ceres::TRUST_REGION;
  options.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  options.linear_solver_type = ceres::DENSE_QR;
  options.max_num_iterations = max_iterations;
  options.function_tolerance = 1e-7;
  options.parameter_tolerance = 1e-5;
  options.num_threads = 1;  // one replay at a time: same answer on any machine
  options.logging_type = ceres::SILENT;
  options.minimizer_progress_to_stdout = false;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  iterations += static_cast<int>(summary.iterations.size());
  if (termination != nullptr) *termination = summary.message;
  return summary.final_cost;
}

}  // namespace stance::design::identify
