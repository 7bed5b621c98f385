#pragma once
// 95 % confidence intervals of the fitted parameters and which ones the recording determines.
// Continuous parameters: from the Jacobian at the optimum, covariance = sigma^2 (J^T J)^-1
// with sigma^2 = sum of squared residuals / (residuals - parameters) (a pseudo-inverse when
// J^T J is rank deficient; the directions it cannot see are undetermined). The residuals are
// samples of continuous signals, correlated from tick to tick: sigma^2 is inflated by the
// residuals' AR(1) effective-sample-size factor (confidence.cpp), and never taken below the
// instruments' noise (ResidualModel::instrument_variance): a noise-free simulated recording
// fits to the optimiser's convergence, and intervals from that residual claimed a delay and
// an intrinsic stiffness the truth lay outside of. The UE delay: from the
// profile of the cost over delay (sim: quantised, no gradient), the delays whose cost rises
// by less than chi^2_1(95 %) / 2 sigma^2 = 1.92 sigma^2 over the best (Ceres' cost is half
// the sum of squares). The others are refitted at both ends of that interval and each one's
// interval also spans its values there: the arms' delayed and intrinsic stiffness trade
// against the delay, and an interval at the best delay alone hid that.
#include <string>
#include <vector>

#include "design/identify/delay_search.hpp"

namespace stance::design::identify {

struct ParameterEstimate {
  std::string name;
  double initial = 0.0;  // the subject's value before the fit
  double estimate = 0.0;
  double lower_95 = 0.0, upper_95 = 0.0;
  bool determined = false;
  std::string why_not;  // when not determined
};

inline constexpr double kMaxRelativeHalfWidth = 0.5;  // CI half-width over 50 % of the estimate

// When the delay was fitted, walks the delay profile out to where the cost has risen past the
// threshold (confidence.cpp says how; a walk that finds a lower cost moves the optimum there,
// updating `fit`), then evaluates the Jacobian at `fit.x` (2 replays per parameter). Leaves
// the model at the fitted delay.
std::vector<ParameterEstimate> confidence_intervals(ResidualModel& model, const ParameterChoice& choice,
                                                    FitOutcome& fit, const FitOptions& options);

}  // namespace stance::design::identify
