#include "design/identify/residuals.hpp"

#include <algorithm>
#include <cmath>

namespace stance::design::identify {

namespace {

const std::vector<double>& recorded(const RecordedColumns& c, std::size_t s) {
  switch (s) {
    case 0: return c.walker_x_n;
    case 1: return c.walker_y_n;
    case 2: return c.cop_x_mm;
    default: return c.cop_y_mm;
  }
}

const std::vector<double>& simulated(const SimulatedSignals& sim, std::size_t s) {
  switch (s) {
    case 0: return sim.walker_x_n;
    case 1: return sim.walker_y_n;
    case 2: return sim.cop_x_mm;
    default: return sim.cop_y_mm;
  }
}

// Below these a signal is flat in the recording; its residuals are then read in units of
// about the sensors' resolution rather than blown up by a near-zero deviation.
constexpr std::array<double, kSignalCount> kMinScale{0.5, 0.5, 0.5, 0.5};  // N, N, mm, mm

// The instruments' noise (1 sigma per sample): the walker's two AMTI MCW-500 handle load
// cells at 0.5 N each per axis, summed (sqrt 2 x 0.5 N), and the plates' CoP, ~0.3 mm per foot
// under a standing load and less for the two feet together (sim/subject_noise.hpp gives the
// same instruments to the simulated subject).
constexpr std::array<double, kSignalCount> kInstrumentNoise{0.71, 0.71, 0.2, 0.2};  // N, N, mm, mm

}  // namespace

double ResidualModel::instrument_variance() const {
  double sum = 0.0;
  for (std::size_t s = 0; s < kSignalCount; ++s) sum += std::pow(kInstrumentNoise[s] / sd_[s], 2);
  return sum / static_cast<double>(kSignalCount) / static_cast<double>(std::max<std::size_t>(1, rows_));
}

ResidualModel::ResidualModel(const RecordedSession& session, const config::Profile& subject,
                             const std::vector<FitParameter>& parameters, const ReplayOptions& options)
    : session_(session),
      parameters_(parameters),
      candidate_(subject),
      initial_delay_(subject.upper_extremity.delay_s),
      replay_(session, options),
      rows_(session.fit_rows.size()) {
  for (std::size_t s = 0; s < kSignalCount; ++s) {
    const std::vector<double>& v = recorded(session_.columns, s);
    double sum = 0.0, lo = INFINITY, hi = -INFINITY;
    for (std::size_t i : session_.fit_rows) {
      sum += v[i];
      lo = std::min(lo, v[i]);
      hi = std::max(hi, v[i]);
    }
    const double mean = sum / static_cast<double>(rows_);
    double ss = 0.0;
    for (std::size_t i : session_.fit_rows) ss += (v[i] - mean) * (v[i] - mean);
    sd_[s] = std::max(std::sqrt(ss / static_cast<double>(rows_)), kMinScale[s]);
    range_[s] = hi - lo;
  }
  residuals_.resize(residual_count());
}

config::Profile ResidualModel::profile_at(const double* x) const {
  config::Profile p = candidate_;
  for (std::size_t k = 0; k < parameters_.size(); ++k) {
    apply_parameter(parameters_[k], x[k] * parameters_[k].initial, p);
  }
  return p;
}

void ResidualModel::evaluate(const double* x, double* residuals) {
  // The candidate is edited in place: no profile is parsed or copied here (World copies it).
  for (std::size_t k = 0; k < parameters_.size(); ++k) {
    apply_parameter(parameters_[k], x[k] * parameters_[k].initial, candidate_);
  }
  const SimulatedSignals& sim = replay_.simulate(candidate_);
  const double per_row = 1.0 / std::sqrt(static_cast<double>(rows_));
  for (std::size_t s = 0; s < kSignalCount; ++s) {
    const std::vector<double>& rec = recorded(session_.columns, s);
    const std::vector<double>& out = simulated(sim, s);
    const double w = per_row / sd_[s];
    for (std::size_t k = 0; k < rows_; ++k) {
      residuals[s * rows_ + k] = (out[k] - rec[session_.fit_rows[k]]) * w;
    }
  }
}

std::vector<SignalError> ResidualModel::errors(const double* x) {
  evaluate(x, residuals_.data());
  std::vector<SignalError> e;
  const double per_row = 1.0 / std::sqrt(static_cast<double>(rows_));
  for (std::size_t s = 0; s < kSignalCount; ++s) {
    double ss = 0.0;
    for (std::size_t k = 0; k < rows_; ++k) {
      const double r = residuals_[s * rows_ + k] * sd_[s] / per_row;
      ss += r * r;
    }
    SignalError se;
    se.name = kSignalNames[s];
    se.rms = std::sqrt(ss / static_cast<double>(rows_));
    se.range = range_[s];
    se.pct_of_range = range_[s] > 0.0 ? 100.0 * se.rms / range_[s] : 0.0;
    e.push_back(se);
  }
  return e;
}

}  // namespace stance::design::identify
