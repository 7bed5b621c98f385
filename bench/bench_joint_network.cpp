// Seed 000's ANN-PD per tick (issue 14's speed target: under 20 us with the network): eq 4 on
// a joint sample, then FeedforwardNetwork::forward on a 9-22-16 network (seed 000 §II.D's
// size), and the forward pass alone. The weights are fixed pseudo-random numbers: the cost
// does not depend on their values (no branches on them but the final clamp).
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstddef>
#include <random>

#include "control/ann_pd_inputs.hpp"
#include "control/feedforward_network.hpp"

namespace {

using namespace stance;
using namespace stance::control;

config::JointNetwork network(std::size_t n, std::size_t h, std::size_t m) {
  std::mt19937_64 rng(14);
  std::normal_distribution<double> w(0.0, 0.5);
  config::JointNetwork c;
  c.inputs = n;
  c.hidden = h;
  c.outputs = m;
  c.input_lo.assign(n, -0.6);
  c.input_hi.assign(n, 0.6);
  c.output_lo.assign(m, 0.0);
  c.output_hi.assign(m, 1.0);
  for (std::size_t k = 0; k < h * n; ++k) c.hidden_weights.push_back(w(rng));
  for (std::size_t k = 0; k < h; ++k) c.hidden_biases.push_back(w(rng));
  for (std::size_t k = 0; k < m * h; ++k) c.output_weights.push_back(w(rng));
  for (std::size_t k = 0; k < m; ++k) c.output_biases.push_back(w(rng));
  return c;
}

JointSample sample_at(long tick) {
  JointSample s;
  for (std::size_t i = 0; i < kJointCount; ++i) {
    s.angle[i] = 0.05 * std::sin(0.01 * static_cast<double>(tick) + static_cast<double>(i));
    s.velocity[i] = 0.2 * std::cos(0.01 * static_cast<double>(tick) + static_cast<double>(i));
  }
  return s;
}

void BM_AnnPdTick_9_22_16(benchmark::State& state) {
  FeedforwardNetwork net = FeedforwardNetwork::from_config(network(9, 22, 16));
  AnnPdGains g;
  g.kp.fill(2.22);  // seed 000 Table III's magnitudes
  g.kd.fill(1.71);
  const JointVector setpoint{};
  long tick = 0;
  for (auto _ : state) {
    const JointSample s = sample_at(tick++);
    const JointVector in = ann_pd_inputs(s, setpoint, g);
    benchmark::DoNotOptimize(net.forward(in).data());
  }
}
BENCHMARK(BM_AnnPdTick_9_22_16);

void BM_Forward(benchmark::State& state) {
  const auto h = static_cast<std::size_t>(state.range(0));
  FeedforwardNetwork net = FeedforwardNetwork::from_config(network(9, h, 16));
  JointVector in{};
  long tick = 0;
  for (auto _ : state) {
    for (std::size_t i = 0; i < kJointCount; ++i)
      in[i] = 0.3 * std::sin(0.01 * static_cast<double>(tick) + static_cast<double>(i));
    ++tick;
    benchmark::DoNotOptimize(net.forward(in).data());
  }
}
BENCHMARK(BM_Forward)->Arg(22)->Arg(64);

}  // namespace

BENCHMARK_MAIN();
