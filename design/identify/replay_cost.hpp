#pragma once
// Ceres' view of the replay: one residual block, all residuals of the recording from one
// parameter block, with a Jacobian by central differences on the scaled parameters (step
// `relative_step` x max(|x|, 1), i.e. 1 % of the parameter's starting value by default).
// Ceres' own numeric differentiation does not respect parameter bounds, and the simulation
// refuses values past them (a negative gain); at a bound the difference here is one-sided.
#include <vector>

#include <ceres/ceres.h>

#include "design/identify/fit_parameters.hpp"
#include "design/identify/residuals.hpp"

namespace stance::design::identify {

class ReplayCost final : public ceres::CostFunction {
 public:
  // central = false: forward differences (one replay per parameter instead of two), for the
  // refits of the delay search; the final fit and the confidence intervals use central ones.
  ReplayCost(ResidualModel& model, const std::vector<FitParameter>& parameters, double relative_step,
             bool central = true);
  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override;

 private:
  ResidualModel& model_;
  std::vector<double> lower_, upper_;  // scaled bounds
  double relative_step_;
  bool central_;
  mutable std::vector<double> x_, plus_, minus_;
};

}  // namespace stance::design::identify
