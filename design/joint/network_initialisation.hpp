#pragma once
// The weights training starts from, as MATLAB's initnw (the default initialisation of the
// feedforwardnet seed 000 used, 000_cc065218b069bf0a.txt §II.D) sets them for inputs already
// normalised to [-1, 1]:
//   tanh layer (Nguyen-Widrow): magnitude 0.7 h^(1/n); each row of W1 a random direction (each
//     element uniform in [-1, 1), the row scaled to that magnitude); b1 = magnitude *
//     linspace(-1, 1, h) * sign(W1[:, 0]) (0 when h = 1), spreading the active regions.
//   linear output layer: W2 and b2 uniform in [-1, 1) (initnw's rands for an unbounded range).
// Drawn from `rng` with data_split.hpp's standard-fixed draws, so a seed gives the same weights
// everywhere.
#include <random>

#include <Eigen/Core>

#include "design/joint/network_residual.hpp"

namespace stance::design::joint {

// The flat parameter vector (FeedforwardNetwork::parameters()' order).
Eigen::VectorXd nguyen_widrow_parameters(const NetworkShape& shape, std::mt19937_64& rng);

}  // namespace stance::design::joint
