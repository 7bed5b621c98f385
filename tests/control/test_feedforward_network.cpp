// Seed 000's static network (control/feedforward_network.hpp): a hand-computed 2-3-2 forward
// pass, the [0, 1] clamp, min-max normalisation, the flat parameter order, the 9-22-16 size,
// and the refusal of inconsistent layers.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

#include "control/feedforward_network.hpp"

namespace stance::control {
namespace {

// The 2-3-2 example. Inputs x in [lo, hi] = [0, 2] and [2, 6]; outputs in [0, 1] and [0.2, 0.6].
//   hidden weights W1 = [[2, 0], [0, -2], [1, 1]],  biases b1 = [ln2 - 1, ln3 - 1, 0]
//   output weights W2 = [[1, 1, 5], [-1, 0.5, 3]],  biases b2 = [-1, -0.3]
// ln2 and ln3 make tanh exact by hand: tanh(ln a) = (a^2 - 1) / (a^2 + 1), so
// tanh(ln2) = 3/5 = 0.6 and tanh(ln3) = 8/10 = 0.8.
FeedforwardNetwork example_2_3_2() {
  FeedforwardLayers l;
  l.hidden_weights.resize(3, 2);
  l.hidden_weights << 2, 0, 0, -2, 1, 1;
  l.hidden_biases.resize(3);
  l.hidden_biases << std::log(2.0) - 1.0, std::log(3.0) - 1.0, 0.0;
  l.output_weights.resize(2, 3);
  l.output_weights << 1, 1, 5, -1, 0.5, 3;
  l.output_biases.resize(2);
  l.output_biases << -1.0, -0.3;
  return FeedforwardNetwork(std::move(l),
                            MinMaxMap(Eigen::Vector2d(0, 2), Eigen::Vector2d(2, 6), "input"),
                            MinMaxMap(Eigen::Vector2d(0, 0.2), Eigen::Vector2d(1, 0.6), "output"));
}

TEST(FeedforwardNetwork, TwoThreeTwoForwardPassMatchesTheHandArithmetic) {
  FeedforwardNetwork net = example_2_3_2();
  ASSERT_EQ(net.inputs(), 2u);
  ASSERT_EQ(net.hidden(), 3u);
  ASSERT_EQ(net.outputs(), 2u);
  // x = (1.5, 3):  x_n = (2 * 1.5 / 2 - 1, 2 * (3 - 2) / 4 - 1) = (0.5, -0.5)
  // W1 x_n = (2 * 0.5, -2 * -0.5, 0.5 - 0.5) = (1, 1, 0)
  // + b1 = (ln2, ln3, 0)  ->  h = tanh(.) = (0.6, 0.8, 0)
  // W2 h = (0.6 + 0.8 + 0, -0.6 + 0.4 + 0) = (1.4, -0.2);  + b2 = (0.4, -0.5)
  // y = lo + (y_n + 1) (hi - lo) / 2 = (0 + 1.4 * 0.5, 0.2 + 0.5 * 0.2) = (0.7, 0.3)
  const std::vector<double> x{1.5, 3.0};
  const Eigen::VectorXd& y = net.forward(x);
  ASSERT_EQ(y.size(), 2);
  EXPECT_NEAR(y[0], 0.7, 1e-14);
  EXPECT_NEAR(y[1], 0.3, 1e-14);
  EXPECT_NEAR(net.unclamped_output()[0], 0.7, 1e-14);
}

TEST(FeedforwardNetwork, ExcitationsAreClampedToZeroOne) {
  FeedforwardNetwork net = example_2_3_2();
  // x = (2, 6): x_n = (1, 1); W1 x_n + b1 = (2 + ln2 - 1, -2 + ln3 - 1, 2)
  {
    const double h0 = std::tanh(1.0 + std::log(2.0)), h1 = std::tanh(std::log(3.0) - 3.0),
                 h2 = std::tanh(2.0);
    const double raw0 = 0.0 + (h0 + h1 + 5 * h2 - 1.0 + 1.0) * 0.5;         // 2.399...: above 1
    const double raw1 = 0.2 + (-h0 + 0.5 * h1 + 3 * h2 - 0.3 + 1.0) * 0.2;  // 0.636: inside
    const Eigen::VectorXd& y = net.forward(std::vector<double>{2.0, 6.0});
    EXPECT_NEAR(net.unclamped_output()[0], raw0, 1e-13);
    EXPECT_GT(raw0, 1.0);
    EXPECT_EQ(y[0], 1.0);
    EXPECT_NEAR(y[1], raw1, 1e-13);
  }
  // x = (0, 2): x_n = (-1, -1); W1 x_n + b1 = (-2 + ln2 - 1, 2 + ln3 - 1, -2)
  {
    const double h0 = std::tanh(std::log(2.0) - 3.0), h1 = std::tanh(1.0 + std::log(3.0)),
                 h2 = std::tanh(-2.0);
    const double raw0 = 0.0 + (h0 + h1 + 5 * h2 - 1.0 + 1.0) * 0.5;  // -2.41...: below 0
    const Eigen::VectorXd& y = net.forward(std::vector<double>{0.0, 2.0});
    EXPECT_NEAR(net.unclamped_output()[0], raw0, 1e-13);
    EXPECT_LT(raw0, 0.0);
    EXPECT_EQ(y[0], 0.0);
  }
}

TEST(FeedforwardNetwork, WrongInputCountIsRefused) {
  FeedforwardNetwork net = example_2_3_2();
  EXPECT_THROW(net.forward(std::vector<double>{1.0, 2.0, 3.0}), std::invalid_argument);
}

TEST(MinMaxMap, MapsLoHiOntoMinusOneOneAndRoundTrips) {
  std::mt19937_64 rng(14);
  std::uniform_real_distribution<double> u(-50.0, 50.0);
  Eigen::VectorXd lo(9), hi(9), x(9);
  for (int k = 0; k < 9; ++k) {
    lo[k] = u(rng);
    hi[k] = lo[k] + 0.01 + std::abs(u(rng));
  }
  const MinMaxMap map(lo, hi, "input");
  Eigen::VectorXd unit(9), back(9);
  map.to_unit(lo, unit);
  EXPECT_TRUE((unit.array() == -1.0).all()) << unit.transpose();
  map.to_unit(hi, unit);
  EXPECT_TRUE((unit.array() == 1.0).all()) << unit.transpose();
  for (int trial = 0; trial < 100; ++trial) {
    for (int k = 0; k < 9; ++k) x[k] = lo[k] + (hi[k] - lo[k]) * (u(rng) / 50.0);  // also outside
    map.to_unit(x, unit);
    map.from_unit(unit, back);
    for (int k = 0; k < 9; ++k) {
      EXPECT_NEAR(back[k], x[k], 1e-12 * (1.0 + std::abs(x[k])));
      EXPECT_NEAR(unit[k], 2.0 * (x[k] - lo[k]) / (hi[k] - lo[k]) - 1.0, 1e-12);
    }
  }
}

TEST(MinMaxMap, RefusesLoNotBelowHiAndNonFinite) {
  EXPECT_THROW(MinMaxMap(Eigen::Vector2d(0, 1), Eigen::Vector2d(1, 1), "input"),
               std::invalid_argument);
  EXPECT_THROW(MinMaxMap(Eigen::Vector2d(0, 2), Eigen::Vector2d(1, 1), "input"),
               std::invalid_argument);
  EXPECT_THROW(MinMaxMap(Eigen::Vector2d(0, NAN), Eigen::Vector2d(1, 1), "input"),
               std::invalid_argument);
  EXPECT_THROW(MinMaxMap(Eigen::VectorXd::Zero(2), Eigen::VectorXd::Ones(3), "input"),
               std::invalid_argument);
}

TEST(FeedforwardNetwork, FlatParametersAreInTheDocumentedOrderAndRoundTrip) {
  FeedforwardNetwork net = example_2_3_2();
  ASSERT_EQ(net.parameter_count(), 3u * (2 + 1) + 2u * (3 + 1));
  const Eigen::VectorXd p = net.parameters();
  // W1 row by row, b1, W2 row by row, b2.
  const double expected[] = {
      2, 0,  0,   -2, 1,    1,   std::log(2.0) - 1.0, std::log(3.0) - 1.0, 0, 1, 1,
      5, -1, 0.5, 3,  -1.0, -0.3};
  ASSERT_EQ(p.size(), 17);
  for (int k = 0; k < 17; ++k) EXPECT_EQ(p[k], expected[k]) << "parameter " << k;

  // Set a changed vector: the second output's bias moves by +0.5 -> its y_n by +0.5 -> y by
  // 0.5 * (0.6 - 0.2) / 2 = 0.1, from 0.3 to 0.4.
  Eigen::VectorXd q = p;
  q[16] += 0.5;
  net.set_parameters(q);
  EXPECT_EQ(net.parameters(), q);
  EXPECT_NEAR(net.forward(std::vector<double>{1.5, 3.0})[1], 0.4, 1e-14);

  EXPECT_THROW(net.set_parameters(Eigen::VectorXd::Zero(16)), std::invalid_argument);
  Eigen::VectorXd bad = q;
  bad[3] = NAN;
  EXPECT_THROW(net.set_parameters(bad), std::invalid_argument);
  EXPECT_EQ(net.parameters(), q) << "a refused vector must leave the network unchanged";
}

config::JointNetwork seed000_shaped(std::size_t n, std::size_t h, std::size_t m) {
  config::JointNetwork c;
  c.inputs = n;
  c.hidden = h;
  c.outputs = m;
  c.input_lo.assign(n, -0.5);
  c.input_hi.assign(n, 0.5);
  c.output_lo.assign(m, 0.0);
  c.output_hi.assign(m, 1.0);
  for (std::size_t k = 0; k < h * n; ++k)
    c.hidden_weights.push_back(0.01 * static_cast<double>(k % 17) - 0.08);
  c.hidden_biases.assign(h, 0.1);
  for (std::size_t k = 0; k < m * h; ++k)
    c.output_weights.push_back(0.02 * static_cast<double>(k % 13) - 0.12);
  c.output_biases.assign(m, -0.2);
  return c;
}

TEST(FeedforwardNetwork, Seed000NineTwentyTwoSixteenHas588Parameters) {
  // Seed 000 §IV: "588 weights and biases in this study".
  const FeedforwardNetwork net = FeedforwardNetwork::from_config(seed000_shaped(9, 22, 16));
  EXPECT_EQ(net.inputs(), 9u);
  EXPECT_EQ(net.hidden(), 22u);
  EXPECT_EQ(net.outputs(), 16u);
  EXPECT_EQ(net.parameter_count(), 588u);
}

TEST(FeedforwardNetwork, FromConfigReadsWeightsRowMajor) {
  config::JointNetwork c = seed000_shaped(2, 3, 2);
  c.input_lo = {0, 2};
  c.input_hi = {2, 6};
  c.output_lo = {0, 0.2};
  c.output_hi = {1, 0.6};
  c.hidden_weights = {2, 0, 0, -2, 1, 1};
  c.hidden_biases = {std::log(2.0) - 1.0, std::log(3.0) - 1.0, 0.0};
  c.output_weights = {1, 1, 5, -1, 0.5, 3};
  c.output_biases = {-1.0, -0.3};
  FeedforwardNetwork net = FeedforwardNetwork::from_config(c);
  EXPECT_EQ(net.parameters(), example_2_3_2().parameters());
  const Eigen::VectorXd& y = net.forward(std::vector<double>{1.5, 3.0});
  EXPECT_NEAR(y[0], 0.7, 1e-14);
  EXPECT_NEAR(y[1], 0.3, 1e-14);
}

TEST(FeedforwardNetwork, InconsistentLayersAreRefusedNamingTheMismatch) {
  auto message_of = [](config::JointNetwork c) -> std::string {
    try {
      FeedforwardNetwork::from_config(c);
    } catch (const std::invalid_argument& e) { return e.what(); }
    return "(accepted)";
  };
  config::JointNetwork c = seed000_shaped(9, 22, 16);
  c.hidden_biases.pop_back();
  EXPECT_NE(message_of(c).find("21 hidden biases"), std::string::npos) << message_of(c);
  c = seed000_shaped(9, 22, 16);
  c.output_hi.pop_back();
  EXPECT_NE(message_of(c).find("output"), std::string::npos) << message_of(c);
  c = seed000_shaped(9, 22, 16);
  c.output_weights.pop_back();
  EXPECT_NE(message_of(c).find("output_layer.weights"), std::string::npos) << message_of(c);
  c = seed000_shaped(9, 22, 16);
  c.hidden_weights[5] = INFINITY;
  EXPECT_NE(message_of(c).find("not finite"), std::string::npos) << message_of(c);
}

}  // namespace
}  // namespace stance::control
