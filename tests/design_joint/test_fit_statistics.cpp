// Table IV's statistics (seed 000 §III) on a hand example, and normalised_mse.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "design/joint/fit_statistics.hpp"

namespace {

using namespace stance;
using namespace stance::design::joint;

// 1-1-1, W1 = 1, b1 = 0, W2 = 1, b2 = 0, input map [-1, 1] (identity), output map [0, 1]:
// y = (tanh(x) + 1) / 2. At x = atanh(u) it predicts (u + 1) / 2.
control::FeedforwardNetwork hand_network() {
  control::FeedforwardLayers l{Eigen::MatrixXd::Ones(1, 1), Eigen::VectorXd::Zero(1),
                               Eigen::MatrixXd::Ones(1, 1), Eigen::VectorXd::Zero(1)};
  return control::FeedforwardNetwork(
      l, control::MinMaxMap(Eigen::VectorXd::Constant(1, -1.0), Eigen::VectorXd::Constant(1, 1.0), "input"),
      control::MinMaxMap(Eigen::VectorXd::Zero(1), Eigen::VectorXd::Ones(1), "output"));
}

// Predictions 0.2, 0.4, 0.6, 0.8.
TrainingData hand_data(const std::vector<double>& targets) {
  const std::vector<double> u{-0.6, -0.2, 0.2, 0.6};
  TrainingData d{Eigen::MatrixXd(1, 4), Eigen::MatrixXd(1, 4)};
  for (Eigen::Index s = 0; s < 4; ++s) {
    d.inputs(0, s) = std::atanh(u[static_cast<std::size_t>(s)]);
    d.targets(0, s) = targets[static_cast<std::size_t>(s)];
  }
  return d;
}

TEST(FitStatistics, PerfectPredictionHasRAndNoError) {
  auto net = hand_network();
  const SetStatistics s = fit_statistics(net, hand_data({0.2, 0.4, 0.6, 0.8}));
  EXPECT_EQ(s.samples, 4u);
  EXPECT_NEAR(s.correlation, 1.0, 1e-14);
  EXPECT_NEAR(s.mean_abs_error, 0.0, 1e-15);
  EXPECT_NEAR(s.sd_abs_error, 0.0, 1e-15);
  EXPECT_NEAR(s.mean_prediction, 0.5, 1e-15);
  EXPECT_NEAR(normalised_mse(net, hand_data({0.2, 0.4, 0.6, 0.8}), std::vector<std::size_t>{0, 1, 2, 3}),
              0.0, 1e-28);
}

TEST(FitStatistics, ErrorsAndCorrelationByHand) {
  // errors (prediction - target) 0.1, -0.1, 0.3, 0.1:
  //   mean 0.1, SD sqrt((0 + 0.04 + 0.04 + 0) / 3) = 0.163299...
  //   |e| mean 0.15, SD sqrt((3 * 0.0025 + 0.0225) / 3) = 0.1
  //   R: centred targets -0.3, 0.1, -0.1, 0.3 and predictions -0.3, -0.1, 0.1, 0.3:
  //   0.16 / sqrt(0.2 * 0.2) = 0.8
  auto net = hand_network();
  const TrainingData d = hand_data({0.1, 0.5, 0.3, 0.7});
  const SetStatistics s = fit_statistics(net, d);
  EXPECT_EQ(s.values, 4u);
  EXPECT_NEAR(s.mean_target, 0.4, 1e-15);
  EXPECT_NEAR(s.mean_prediction, 0.5, 1e-15);
  EXPECT_NEAR(s.mean_error, 0.1, 1e-15);
  EXPECT_NEAR(s.sd_error, std::sqrt(0.08 / 3.0), 1e-14);
  EXPECT_NEAR(s.mean_abs_error, 0.15, 1e-15);
  EXPECT_NEAR(s.sd_abs_error, 0.1, 1e-14);
  EXPECT_NEAR(s.correlation, 0.8, 1e-14);
  // In normalised units (output map [0, 1] doubles the errors): mean of (2e)^2 = 4 * 0.03 = 0.12.
  const std::vector<std::size_t> all{0, 1, 2, 3};
  EXPECT_NEAR(normalised_mse(net, d, all), 0.12, 1e-14);
  // A subset: samples 1 and 2 only.
  const SetStatistics sub = fit_statistics(net, d, std::vector<std::size_t>{1, 2});
  EXPECT_NEAR(sub.mean_error, 0.1, 1e-15);
  EXPECT_NEAR(sub.mean_abs_error, 0.2, 1e-15);
}

TEST(FitStatistics, RefusesAnEmptySetAnIndexOutOfRangeAndAWrongShape) {
  auto net = hand_network();
  const TrainingData d = hand_data({0.1, 0.5, 0.3, 0.7});
  EXPECT_THROW(fit_statistics(net, d, std::vector<std::size_t>{}), std::invalid_argument);
  try {
    fit_statistics(net, d, std::vector<std::size_t>{4});
    FAIL() << "index 4 of 4 accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("sample index 4"), std::string::npos) << e.what();
  }
  TrainingData wide{Eigen::MatrixXd::Zero(2, 4), Eigen::MatrixXd::Zero(1, 4)};
  try {
    fit_statistics(net, wide);
    FAIL() << "2 inputs accepted by a 1-input network";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("2 inputs"), std::string::npos) << e.what();
  }
}

}  // namespace
