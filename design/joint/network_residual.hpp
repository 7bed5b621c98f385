#pragma once
// One sample's residual for Levenberg-Marquardt, r = y_n(x_n; p) - t_n in normalised units
// ([-1, 1], the network's min-max maps), and its Jacobian dr/dp by backpropagation through the
// tanh hidden layer (control/feedforward_network.hpp's structure):
//   a = W1 x_n + b1,  h = tanh(a),  y_n = W2 h + b2
//   dr_k/dW2[k][j] = h_j                     dr_k/db2[k] = 1     (0 for the other outputs)
//   dr_k/dW1[j][i] = W2[k][j] (1 - h_j^2) x_n_i                dr_k/db1[j] = W2[k][j] (1 - h_j^2)
// p is the flat vector in FeedforwardNetwork::parameters()' order: W1 row by row, b1, W2 row by
// row, b2. Pure arithmetic on raw arrays, as Ceres hands them over.
#include <cstddef>

namespace stance::design::joint {

struct NetworkShape {
  std::size_t inputs = 0, hidden = 0, outputs = 0;
  std::size_t parameter_count() const { return hidden * (inputs + 1) + outputs * (hidden + 1); }
};

// Writes `outputs` residuals; when `jacobian` is not null, also the outputs x parameter_count()
// Jacobian, row-major (Ceres' layout). `hidden_work` must hold `hidden` doubles.
void network_residual(const NetworkShape& shape, const double* parameters, const double* input_unit,
                      const double* target_unit, double* residuals, double* jacobian,
                      double* hidden_work);

}  // namespace stance::design::joint
