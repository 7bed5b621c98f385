#pragma once
// The residuals of a fit: recorded minus simulated walker force (x, y) and CoP (x, y) at the
// fitted rows, each signal divided by its standard deviation in the recording over those rows
// so that newtons and millimetres weigh comparably, and by sqrt(rows) so the cost reads as a
// mean. The parameters are scaled to O(1): x_i = value_i / initial_i.
#include <array>
#include <string>
#include <vector>

#include "config/profile.hpp"
#include "design/identify/fit_parameters.hpp"
#include "design/identify/recorded_session.hpp"
#include "design/identify/replay.hpp"

namespace stance::design::identify {

inline constexpr std::size_t kSignalCount = 4;
inline constexpr std::array<const char*, kSignalCount> kSignalNames{"walker_x_n", "walker_y_n",
                                                                    "cop_x_mm", "cop_y_mm"};

struct SignalError {
  std::string name;
  double rms = 0.0;           // recorded minus simulated, in the signal's unit
  double range = 0.0;         // the recording's max - min over the fitted rows
  double pct_of_range = 0.0;  // 100 rms / range
};

class ResidualModel {
 public:
  // Keeps references to `session` and `parameters`, copies `subject`.
  ResidualModel(const RecordedSession& session, const config::Profile& subject,
                const std::vector<FitParameter>& parameters, const ReplayOptions& options);

  std::size_t residual_count() const { return kSignalCount * rows_; }
  std::size_t parameter_count() const { return parameters_.size(); }
  // The UE delay the next evaluations use (searched outside the least squares).
  void set_delay(double delay_s) { candidate_.upper_extremity.delay_s = delay_s; }
  double delay() const { return candidate_.upper_extremity.delay_s; }
  double initial_delay() const { return initial_delay_; }  // the subject's

  // Simulates the recording with scaled parameters `x` and writes residual_count() residuals.
  void evaluate(const double* x, double* residuals);
  // The subject with scaled parameters `x` (and the current delay).
  config::Profile profile_at(const double* x) const;
  // Per signal fit errors at `x`.
  std::vector<SignalError> errors(const double* x);
  std::uint64_t simulations() const { return replay_.simulations(); }
  // The variance of one residual that the instruments' noise alone gives (walker load cells,
  // force plates), in the residuals' units: no recording tells the parameters apart better
  // than its instruments resolve, however small its fit residual (a noise-free simulation).
  double instrument_variance() const;

 private:
  const RecordedSession& session_;
  const std::vector<FitParameter>& parameters_;
  config::Profile candidate_;
  double initial_delay_ = 0.0;
  Replay replay_;
  std::size_t rows_ = 0;
  std::array<double, kSignalCount> sd_{};
  std::array<double, kSignalCount> range_{};
  std::vector<double> residuals_;  // for errors()
};

}  // namespace stance::design::identify
