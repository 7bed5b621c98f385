// The ANN-PD path the tick runs, eq 4 then FeedforwardNetwork::forward on a 9-22-16 network,
// must not allocate (it runs on the control thread); allocation_counter.cpp counts.
#include <gtest/gtest.h>

#include <cmath>

#include "allocation_counter.hpp"
#include "control/ann_pd_inputs.hpp"
#include "control/feedforward_network.hpp"

namespace stance::control {
namespace {

TEST(NetworkAllocation, EqFourAndForwardAreAllocationFree) {
  config::JointNetwork c;
  c.inputs = 9;
  c.hidden = 22;
  c.outputs = 16;
  c.input_lo.assign(9, -0.5);
  c.input_hi.assign(9, 0.5);
  c.output_lo.assign(16, 0.0);
  c.output_hi.assign(16, 1.0);
  for (int k = 0; k < 22 * 9; ++k) c.hidden_weights.push_back(std::sin(0.37 * k));
  c.hidden_biases.assign(22, 0.1);
  for (int k = 0; k < 16 * 22; ++k) c.output_weights.push_back(0.3 * std::cos(0.11 * k));
  c.output_biases.assign(16, -0.1);
  FeedforwardNetwork net = FeedforwardNetwork::from_config(c);
  AnnPdGains g;
  g.kp.fill(2.0);
  g.kd.fill(0.5);
  const JointVector setpoint{};
  JointSample s;

  double sum = 0.0;
  const long before = testing::allocations();
  for (int tick = 0; tick < 2000; ++tick) {
    for (std::size_t i = 0; i < kJointCount; ++i) {
      s.angle[i] = 0.05 * std::sin(0.01 * tick + static_cast<double>(i));
      s.velocity[i] = 0.1 * std::cos(0.01 * tick + static_cast<double>(i));
    }
    const JointVector in = ann_pd_inputs(s, setpoint, g);
    sum += net.forward(in).sum();
  }
  EXPECT_EQ(testing::allocations() - before, 0);
  EXPECT_TRUE(std::isfinite(sum));
}

}  // namespace
}  // namespace stance::control
