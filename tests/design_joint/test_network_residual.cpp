// network_residual.hpp's analytic Jacobian (backpropagation through tanh) against central
// differences, and its forward pass against control::FeedforwardNetwork's (the flat order).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "control/feedforward_network.hpp"
#include "design/joint/data_split.hpp"
#include "design/joint/network_residual.hpp"

namespace {

using namespace stance::design::joint;

struct Case {
  NetworkShape shape{4, 5, 3};
  Eigen::VectorXd p, x, t;
};

Case random_case(std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  Case c;
  c.p.resize(static_cast<Eigen::Index>(c.shape.parameter_count()));
  for (Eigen::Index k = 0; k < c.p.size(); ++k) c.p[k] = 1.5 * uniform_symmetric(rng);
  c.x.resize(4);
  c.t.resize(3);
  for (Eigen::Index k = 0; k < 4; ++k) c.x[k] = uniform_symmetric(rng);
  for (Eigen::Index k = 0; k < 3; ++k) c.t[k] = uniform_symmetric(rng);
  return c;
}

TEST(NetworkResidual, AnalyticJacobianMatchesCentralDifferences) {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    Case c = random_case(seed);
    const std::size_t m = c.shape.outputs, p = c.shape.parameter_count();
    std::vector<double> r(m), jac(m * p), hid(c.shape.hidden), rp(m), rm(m);
    network_residual(c.shape, c.p.data(), c.x.data(), c.t.data(), r.data(), jac.data(), hid.data());
    for (std::size_t q = 0; q < p; ++q) {
      const double step = 1e-5 * std::max(1.0, std::abs(c.p[static_cast<Eigen::Index>(q)]));
      Eigen::VectorXd plus = c.p, minus = c.p;
      plus[static_cast<Eigen::Index>(q)] += step;
      minus[static_cast<Eigen::Index>(q)] -= step;
      network_residual(c.shape, plus.data(), c.x.data(), c.t.data(), rp.data(), nullptr, hid.data());
      network_residual(c.shape, minus.data(), c.x.data(), c.t.data(), rm.data(), nullptr, hid.data());
      for (std::size_t k = 0; k < m; ++k) {
        const double numeric = (rp[k] - rm[k]) / (2.0 * step);
        const double analytic = jac[k * p + q];
        EXPECT_NEAR(analytic, numeric, 1e-6 * std::max(std::abs(analytic), std::abs(numeric)) + 1e-10)
            << "seed " << seed << ", output " << k << ", parameter " << q;
      }
    }
  }
}

TEST(NetworkResidual, ForwardPassIsTheNetworksInTheFlatOrder) {
  Case c = random_case(7);
  const auto n = static_cast<Eigen::Index>(c.shape.inputs), h = static_cast<Eigen::Index>(c.shape.hidden),
             m = static_cast<Eigen::Index>(c.shape.outputs);
  stance::control::FeedforwardNetwork net(
      {Eigen::MatrixXd::Zero(h, n), Eigen::VectorXd::Zero(h), Eigen::MatrixXd::Zero(m, h),
       Eigen::VectorXd::Zero(m)},
      stance::control::MinMaxMap(Eigen::VectorXd::Constant(n, -1.0), Eigen::VectorXd::Constant(n, 1.0), "input"),
      stance::control::MinMaxMap(Eigen::VectorXd::Constant(m, -1.0), Eigen::VectorXd::Constant(m, 1.0), "output"));
  net.set_parameters(c.p);
  net.forward(std::span<const double>(c.x.data(), c.shape.inputs));
  std::vector<double> r(c.shape.outputs), hid(c.shape.hidden);
  network_residual(c.shape, c.p.data(), c.x.data(), c.t.data(), r.data(), nullptr, hid.data());
  for (Eigen::Index k = 0; k < m; ++k) {
    EXPECT_NEAR(r[static_cast<std::size_t>(k)] + c.t[k], net.unclamped_output()[k], 1e-14) << "output " << k;
  }
}

}  // namespace
