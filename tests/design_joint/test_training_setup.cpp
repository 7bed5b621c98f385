// What training starts from and how it counts: Nguyen-Widrow initial weights, min-max maps of
// constant rows, the epoch cap, and Table IV's extra set.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "design/joint/fit_statistics.hpp"
#include "design/joint/network_initialisation.hpp"
#include "design/joint/network_training.hpp"
#include "design/joint/training_data.hpp"
#include "joint_test_data.hpp"

namespace {

using namespace stance::design::joint;
using stance::design::joint::testing::smooth_mapping;

TEST(NetworkInitialisation, NguyenWidrowMagnitudeAndBiasSpread) {
  const NetworkShape shape{9, 22, 16};
  std::mt19937_64 rng(0);
  const Eigen::VectorXd p = nguyen_widrow_parameters(shape, rng);
  ASSERT_EQ(p.size(), 588);
  const double magnitude = 0.7 * std::pow(22.0, 1.0 / 9.0);
  for (Eigen::Index j = 0; j < 22; ++j) {
    EXPECT_NEAR(p.segment(j * 9, 9).norm(), magnitude, 1e-12) << "hidden row " << j;
    const double spread = -1.0 + 2.0 * static_cast<double>(j) / 21.0;
    EXPECT_NEAR(std::abs(p[198 + j]), magnitude * std::abs(spread), 1e-12) << "hidden bias " << j;
  }
  const Eigen::VectorXd output = p.tail(16 * 23);
  EXPECT_LE(output.cwiseAbs().maxCoeff(), 1.0);
  std::mt19937_64 again(0);
  EXPECT_TRUE(nguyen_widrow_parameters(shape, again) == p);
}

TEST(TrainingData, ConstantRowGetsGainOneAndStillTrains) {
  Eigen::MatrixXd rows(2, 3);
  rows << 0.0, 0.5, 1.0,  //
      0.3, 0.3, 0.3;
  const auto map = min_max_of_rows(rows, "output");
  EXPECT_EQ(map.lo()[1], 0.3);
  EXPECT_EQ(map.hi()[1], 2.3);
  TrainingData d = smooth_mapping(50, 2);
  d.targets.row(1).setConstant(0.25);  // a muscle never excited differently
  TrainingOptions o;
  o.hidden = 3;
  o.max_epochs = 5;
  TrainingResult r = train_network(d, o);
  EXPECT_TRUE(std::isfinite(r.history.back().training_mse));
}

TEST(NetworkTraining, EpochCapCountsAcceptedStepsAndZeroGivesTheInitialWeights) {
  const TrainingData d = smooth_mapping(100, 5);
  TrainingOptions o;
  o.hidden = 5;
  o.max_epochs = 7;
  const TrainingResult capped = train_network(d, o);
  EXPECT_EQ(capped.stop, TrainingStop::epoch_cap);
  ASSERT_EQ(capped.history.size(), 8u);
  for (std::size_t k = 1; k < capped.history.size(); ++k) {
    EXPECT_EQ(capped.history[k].epoch, k);
    EXPECT_LT(capped.history[k].training_mse, capped.history[k - 1].training_mse) << "epoch " << k;
  }
  o.max_epochs = 0;
  const TrainingResult initial = train_network(d, o);
  ASSERT_EQ(initial.history.size(), 1u);
  EXPECT_EQ(initial.best_epoch, 0u);
  std::mt19937_64 rng(o.seed);
  (void)split_samples(d.samples(), rng);  // the split draws first, then the weights
  EXPECT_TRUE(initial.network.parameters() == nguyen_widrow_parameters({3, 5, 2}, rng));
  EXPECT_EQ(initial.history[0].training_mse, capped.history[0].training_mse);
}

TEST(FitStatistics, TableIvRowsAreTheSplitsSetsAndTheExtraSet) {
  const TrainingData d = smooth_mapping(100, 6);
  TrainingOptions o;
  o.hidden = 5;
  o.max_epochs = 20;
  TrainingResult r = train_network(d, o);
  const TrainingData random = smooth_mapping(40, 99);
  const NetworkStatistics t = table_iv_statistics(r.network, d, r.split, &random);
  EXPECT_EQ(t.training.samples, 70u);
  EXPECT_EQ(t.testing.samples, 20u);
  EXPECT_EQ(t.validation.samples, 10u);
  ASSERT_TRUE(t.has_extra);
  EXPECT_EQ(t.extra.samples, 40u);
  EXPECT_EQ(t.extra.values, 80u);
  EXPECT_EQ(t.validation.mean_abs_error,
            fit_statistics(r.network, d, r.split.validation).mean_abs_error);
  EXPECT_GT(t.extra.correlation, 0.9);
}

}  // namespace
