// Seed 000 §II.D's training (design/joint/network_training.hpp): LM to MSE < 0.001 on a smooth
// mapping, the early stop with the best-validation weights, determinism, refusals.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <stdexcept>
#include <string>

#include "design/joint/fit_statistics.hpp"
#include "design/joint/network_training.hpp"
#include "joint_test_data.hpp"

namespace {

using namespace stance::design::joint;
using stance::design::joint::testing::noisy_curve;
using stance::design::joint::testing::smooth_mapping;

std::string refusal(const TrainingData& d, const TrainingOptions& o = {}) {
  try {
    train_network(d, o);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(NetworkTraining, LevenbergMarquardtReachesMseBelow1e3OnASmoothMapping) {
  const TrainingData d = smooth_mapping(300, 11);
  TrainingOptions o;
  o.hidden = 8;
  o.seed = 0;
  o.max_epochs = 300;
  TrainingResult r = train_network(d, o);
  // The training MSE in normalised units ([-1, 1] outputs), the quantity LM minimises.
  std::size_t first_below = 0;
  while (first_below < r.history.size() && !(r.history[first_below].training_mse < 1e-3)) ++first_below;
  std::cout << "3-8-2 smooth mapping: training MSE < 1e-3 at epoch " << first_below << ", best epoch "
            << r.best_epoch << " (" << to_string(r.stop) << "), validation MSE "
            << r.history[r.best_epoch].validation_mse << "\n";
  ASSERT_LT(first_below, r.history.size()) << "never below 1e-3";
  EXPECT_LE(first_below, 20u);  // epoch 10 measured (seed 0)
  // The returned (best-validation) network generalises: every set below 1e-3 too.
  EXPECT_LT(normalised_mse(r.network, d, r.split.training), 1e-3);
  EXPECT_LT(normalised_mse(r.network, d, r.split.testing), 1e-3);
  EXPECT_LT(normalised_mse(r.network, d, r.split.validation), 1e-3);
  const NetworkStatistics t = table_iv_statistics(r.network, d, r.split, nullptr);
  EXPECT_GT(t.testing.correlation, 0.99);
}

TEST(NetworkTraining, MseGoalStopsAtTheFirstEpochBelowIt) {
  const TrainingData d = smooth_mapping(300, 11);
  TrainingOptions o;
  o.hidden = 8;
  o.max_epochs = 300;
  o.mse_goal = 1e-3;
  const TrainingResult r = train_network(d, o);
  EXPECT_EQ(r.stop, TrainingStop::mse_goal);
  EXPECT_LE(r.history.back().training_mse, 1e-3);
  EXPECT_GT(r.history[r.history.size() - 2].training_mse, 1e-3);
}

TEST(NetworkTraining, EarlyStopReturnsTheBestValidationWeights) {
  const TrainingData d = noisy_curve(60, 3);
  TrainingOptions o;
  o.hidden = 30;  // 91 weights for 42 training samples: it overfits the noise
  o.max_epochs = 3000;
  TrainingResult r = train_network(d, o);
  std::cout << "1-30-1 noisy curve: " << to_string(r.stop) << " after " << r.history.size() - 1
            << " epochs, best epoch " << r.best_epoch << "\n";
  ASSERT_EQ(r.stop, TrainingStop::validation_failures) << r.solver_report;
  EXPECT_LT(r.history.size() - 1, o.max_epochs);
  double lowest = std::numeric_limits<double>::infinity();
  for (const EpochRecord& e : r.history) lowest = std::min(lowest, e.validation_mse);
  EXPECT_EQ(r.history[r.best_epoch].validation_mse, lowest);
  EXPECT_EQ(normalised_mse(r.network, d, r.split.validation), lowest);
  // 250 epochs without a better validation error after the best; the training error kept falling.
  EXPECT_GE(r.history.size() - 1, r.best_epoch + o.max_validation_failures);
  EXPECT_LT(r.history.back().training_mse, r.history[r.best_epoch].training_mse);
}

TEST(NetworkTraining, SameSeedSameWeightsBitForBitAnotherSeedOthers) {
  const TrainingData d = smooth_mapping(200, 4);
  TrainingOptions o;
  o.hidden = 6;
  o.max_epochs = 40;
  const TrainingResult a = train_network(d, o), b = train_network(d, o);
  EXPECT_TRUE(a.network.parameters() == b.network.parameters());
  ASSERT_EQ(a.history.size(), b.history.size());
  for (std::size_t k = 0; k < a.history.size(); ++k) {
    EXPECT_EQ(a.history[k].training_mse, b.history[k].training_mse) << "epoch " << k;
    EXPECT_EQ(a.history[k].validation_mse, b.history[k].validation_mse) << "epoch " << k;
  }
  o.seed = 1;
  const TrainingResult c = train_network(d, o);
  EXPECT_FALSE(a.network.parameters() == c.network.parameters());
  EXPECT_NE(a.split.training, c.split.training);
}

TEST(NetworkTraining, NormalisationMapsComeFromTheData) {
  const TrainingData d = smooth_mapping(100, 9);
  TrainingOptions o;
  o.hidden = 4;
  o.max_epochs = 2;
  const TrainingResult r = train_network(d, o);
  EXPECT_TRUE(r.network.input_map().lo() == d.inputs.rowwise().minCoeff());
  EXPECT_TRUE(r.network.input_map().hi() == d.inputs.rowwise().maxCoeff());
  EXPECT_TRUE(r.network.output_map().lo() == d.targets.rowwise().minCoeff());
  EXPECT_TRUE(r.network.output_map().hi() == d.targets.rowwise().maxCoeff());
}

TEST(NetworkTraining, RefusesEmptyMismatchedAndNonFiniteData) {
  EXPECT_NE(refusal(TrainingData{}).find("is empty"), std::string::npos) << refusal(TrainingData{});
  TrainingData mismatched{Eigen::MatrixXd::Zero(3, 20), Eigen::MatrixXd::Zero(2, 19)};
  EXPECT_NE(refusal(mismatched).find("20 input samples but 19 target samples"), std::string::npos)
      << refusal(mismatched);
  TrainingData bad = smooth_mapping(20, 1);
  bad.targets(1, 13) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(refusal(bad).find("target 1 of sample 13 is not finite"), std::string::npos) << refusal(bad);
  bad = smooth_mapping(20, 1);
  bad.inputs(2, 5) = std::numeric_limits<double>::infinity();
  EXPECT_NE(refusal(bad).find("input 2 of sample 5 is not finite"), std::string::npos) << refusal(bad);
  EXPECT_NE(refusal(smooth_mapping(9, 1)).find("9 samples"), std::string::npos);
  TrainingOptions no_hidden;
  no_hidden.hidden = 0;
  EXPECT_NE(refusal(smooth_mapping(20, 1), no_hidden).find("hidden"), std::string::npos);
}

}  // namespace
