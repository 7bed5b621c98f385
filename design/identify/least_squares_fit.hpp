#pragma once
// The fit: Ceres Levenberg-Marquardt on the scaled continuous parameters, with the bounds of
// config/model_bounds.toml and central numeric differences (each parameter is O(1) after
// scaling by its starting value, so one relative step suits all), inside an outer 1-D search
// over the UE delay. The delay is a delay line quantised to the physics step in the
// simulation (sim/upper_extremity.cpp), so the cost is piecewise constant in it and its
// gradient is zero: it is searched outside the least squares (delay_search.cpp).
#include <cstdint>
#include <string>
#include <vector>

#include "design/identify/fit_parameters.hpp"
#include "design/identify/residuals.hpp"

namespace stance::design::identify {

struct FitOptions {
  int max_iterations = 10;      // of the final least squares
  int search_iterations = 3;    // of each refit during the delay search
  double relative_step = 1e-2;  // central difference step, scaled units (1 % of the start)
  double coarse_delay_step_s = 0.010;
  double physics_step_s = 0.001;  // the sim's delay quantum (SimOptions' 1 kHz)
};

struct DelayPoint {
  double delay_s = 0.0;
  double cost = 0.0;
  bool refitted = false;  // the others refitted at this delay; else held at the optimum
};

struct FitOutcome {
  std::vector<double> x;  // scaled continuous parameters at the optimum
  double delay_s = 0.0;
  bool delay_fitted = false;
  double cost = 0.0;  // Ceres' cost: 1/2 sum of squared residuals
  std::vector<DelayPoint> delay_profile;  // sorted by delay (confidence.cpp fills it)
  int iterations = 0;                     // least-squares iterations, all fits
  std::string termination;                // of the final fit
};

enum class Differences { central, forward };

// One bounded least-squares fit at the model's current delay from `x` (updated in place).
// Returns the final cost; adds the iterations done to `iterations`.
double least_squares(ResidualModel& model, const std::vector<FitParameter>& parameters,
                     std::vector<double>& x, int max_iterations, double relative_step,
                     int& iterations, std::string* termination = nullptr,
                     Differences differences = Differences::central);

// Ceres' cost (1/2 sum of squares) at `x` and the model's current delay: one simulation.
double cost_at(ResidualModel& model, const std::vector<double>& x);

}  // namespace stance::design::identify
