#include "design/joint/network_residual.hpp"

#include <algorithm>
#include <cmath>

namespace stance::design::joint {

void network_residual(const NetworkShape& shape, const double* parameters, const double* input_unit,
                      const double* target_unit, double* residuals, double* jacobian,
                      double* hidden_work) {
  const std::size_t n = shape.inputs, h = shape.hidden, m = shape.outputs;
  const double* w1 = parameters;       // h x n, row-major
  const double* b1 = w1 + h * n;       // h
  const double* w2 = b1 + h;           // m x h, row-major
  const double* b2 = w2 + m * h;       // m
  double* hid = hidden_work;
  for (std::size_t j = 0; j < h; ++j) {
    double a = b1[j];
    for (std::size_t i = 0; i < n; ++i) a += w1[j * n + i] * input_unit[i];
    hid[j] = std::tanh(a);
  }
  for (std::size_t k = 0; k < m; ++k) {
    double y = b2[k];
    for (std::size_t j = 0; j < h; ++j) y += w2[k * h + j] * hid[j];
    residuals[k] = y - target_unit[k];
  }
  if (jacobian == nullptr) return;
  const std::size_t p = shape.parameter_count();
  const std::size_t b1_at = h * n, w2_at = b1_at + h, b2_at = w2_at + m * h;
  for (std::size_t k = 0; k < m; ++k) {
    double* row = jacobian + k * p;
    std::fill(row, row + p, 0.0);
    for (std::size_t j = 0; j < h; ++j) {
      const double back = w2[k * h + j] * (1.0 - hid[j] * hid[j]);  // dy_k/da_j
      for (std::size_t i = 0; i < n; ++i) row[j * n + i] = back * input_unit[i];
      row[b1_at + j] = back;
      row[w2_at + k * h + j] = hid[j];
    }
    row[b2_at + k] = 1.0;
  }
}

}  // namespace stance::design::joint
