#include "design/identify/replay_cost.hpp"

#include <algorithm>
#include <cmath>

namespace stance::design::identify {

ReplayCost::ReplayCost(ResidualModel& model, const std::vector<FitParameter>& parameters,
                       double relative_step, bool central)
    : model_(model), relative_step_(relative_step), central_(central) {
  for (const FitParameter& p : parameters) {
    lower_.push_back(p.bound.lower / p.initial);
    upper_.push_back(p.bound.upper / p.initial);
  }
  set_num_residuals(static_cast<int>(model.residual_count()));
  mutable_parameter_block_sizes()->push_back(static_cast<int>(parameters.size()));
  plus_.resize(model.residual_count());
  minus_.resize(model.residual_count());
}

bool ReplayCost::Evaluate(double const* const* parameters, double* residuals, double** jacobians) const {
  const std::size_t p = lower_.size();
  const std::size_t m = model_.residual_count();
  x_.assign(parameters[0], parameters[0] + p);
  model_.evaluate(x_.data(), residuals);
  if (jacobians == nullptr || jacobians[0] == nullptr) return true;
  double* j = jacobians[0];  // row-major m x p
  for (std::size_t k = 0; k < p; ++k) {
    const double x0 = x_[k];
    const double h = relative_step_ * std::max(std::abs(x0), 1.0);
    const bool up = x0 + h <= upper_[k];
    const bool down = x0 - h >= lower_[k] && (central_ || !up);
    const double hi = up ? x0 + h : x0;
    const double lo = down ? x0 - h : x0;
    if (up) {
      x_[k] = hi;
      model_.evaluate(x_.data(), plus_.data());
    } else {
      std::copy(residuals, residuals + m, plus_.begin());
    }
    if (down) {
      x_[k] = lo;
      model_.evaluate(x_.data(), minus_.data());
    } else {
      std::copy(residuals, residuals + m, minus_.begin());
    }
    x_[k] = x0;
    const double inv = 1.0 / (hi - lo);
    for (std::size_t i = 0; i < m; ++i) j[i * p + k] = (plus_[i] - minus_[i]) * inv;
  }
  return true;
}

}  // namespace stance::design::identify
