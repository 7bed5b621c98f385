#include "design/joint/fit_statistics.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace stance::design::joint {
namespace {

void check_shapes(const control::FeedforwardNetwork& network, const TrainingData& data,
                  std::span<const std::size_t> samples, const char* who) {
  if (static_cast<std::size_t>(data.inputs.rows()) != network.inputs() ||
      static_cast<std::size_t>(data.targets.rows()) != network.outputs()) {
    throw std::invalid_argument(std::string(who) + ": the data has " +
                                std::to_string(data.inputs.rows()) + " inputs and " +
                                std::to_string(data.targets.rows()) + " outputs, the network " +
                                std::to_string(network.inputs()) + " and " +
                                std::to_string(network.outputs()));
  }
  if (data.inputs.cols() != data.targets.cols()) {
    throw std::invalid_argument(std::string(who) + ": the data has " +
                                std::to_string(data.inputs.cols()) + " input samples but " +
                                std::to_string(data.targets.cols()) + " target samples");
  }
  for (std::size_t s : samples) {
    if (s >= data.samples()) {
      throw std::invalid_argument(std::string(who) + ": sample index " + std::to_string(s) +
                                  " is out of range (the data holds " +
                                  std::to_string(data.samples()) + ")");
    }
  }
}

const Eigen::VectorXd& predict(control::FeedforwardNetwork& network, const TrainingData& data,
                               std::size_t s) {
  network.forward(std::span<const double>(data.inputs.col(static_cast<Eigen::Index>(s)).data(),
                                          network.inputs()));
  return network.unclamped_output();
}

}  // namespace

double normalised_mse(control::FeedforwardNetwork& network, const TrainingData& data,
                      std::span<const std::size_t> samples) {
  check_shapes(network, data, samples, "normalised_mse");
  if (samples.empty()) return 0.0;
  const auto m = static_cast<Eigen::Index>(network.outputs());
  Eigen::VectorXd y(m), t(m);
  double sum = 0.0;
  for (std::size_t s : samples) {
    network.output_map().to_unit(predict(network, data, s), y);
    network.output_map().to_unit(data.targets.col(static_cast<Eigen::Index>(s)), t);
    sum += (y - t).squaredNorm();
  }
  return sum / (static_cast<double>(samples.size()) * static_cast<double>(m));
}

SetStatistics fit_statistics(control::FeedforwardNetwork& network, const TrainingData& data,
                             std::span<const std::size_t> samples) {
  check_shapes(network, data, samples, "fit_statistics");
  if (samples.empty()) throw std::invalid_argument("fit_statistics: the set holds no samples");
  const auto m = static_cast<Eigen::Index>(network.outputs());
  // Two passes over the pooled values: means first, then centred sums (stabler than raw moments
  // for R, whose inputs sit near 0.4 with a spread of ~0.1).
  std::vector<double> target, prediction;
  target.reserve(samples.size() * static_cast<std::size_t>(m));
  prediction.reserve(target.capacity());
  for (std::size_t s : samples) {
    const Eigen::VectorXd& y = predict(network, data, s);
    for (Eigen::Index k = 0; k < m; ++k) {
      target.push_back(data.targets(k, static_cast<Eigen::Index>(s)));
      prediction.push_back(y[k]);
    }
  }
  SetStatistics out;
  out.samples = samples.size();
  out.values = target.size();
  const double count = static_cast<double>(out.values);
  double st = 0.0, sp = 0.0, se = 0.0, sa = 0.0;
  for (std::size_t v = 0; v < target.size(); ++v) {
    const double e = prediction[v] - target[v];
    st += target[v];
    sp += prediction[v];
    se += e;
    sa += std::abs(e);
  }
  out.mean_target = st / count;
  out.mean_prediction = sp / count;
  out.mean_error = se / count;
  out.mean_abs_error = sa / count;
  double ctt = 0.0, cpp = 0.0, ctp = 0.0, cee = 0.0, caa = 0.0;
  for (std::size_t v = 0; v < target.size(); ++v) {
    const double dt = target[v] - out.mean_target, dp = prediction[v] - out.mean_prediction;
    const double e = prediction[v] - target[v];
    ctt += dt * dt;
    cpp += dp * dp;
    ctp += dt * dp;
    cee += (e - out.mean_error) * (e - out.mean_error);
    caa += (std::abs(e) - out.mean_abs_error) * (std::abs(e) - out.mean_abs_error);
  }
  const double dof = count > 1.0 ? count - 1.0 : 1.0;
  out.sd_error = count > 1.0 ? std::sqrt(cee / dof) : 0.0;
  out.sd_abs_error = count > 1.0 ? std::sqrt(caa / dof) : 0.0;
  out.correlation = (ctt > 0.0 && cpp > 0.0) ? ctp / std::sqrt(ctt * cpp)
                                             : std::numeric_limits<double>::quiet_NaN();
  return out;
}

SetStatistics fit_statistics(control::FeedforwardNetwork& network, const TrainingData& data) {
  std::vector<std::size_t> all(data.samples());
  for (std::size_t s = 0; s < all.size(); ++s) all[s] = s;
  return fit_statistics(network, data, all);
}

NetworkStatistics table_iv_statistics(control::FeedforwardNetwork& network, const TrainingData& data,
                                      const DataSplit& split, const TrainingData* extra) {
  NetworkStatistics out;
  out.training = fit_statistics(network, data, split.training);
  out.testing = fit_statistics(network, data, split.testing);
  out.validation = fit_statistics(network, data, split.validation);
  if (extra != nullptr) {
    check_training_data(*extra, "the extra (random posture) set");
    out.extra = fit_statistics(network, *extra);
    out.has_extra = true;
  }
  return out;
}

}  // namespace stance::design::joint
