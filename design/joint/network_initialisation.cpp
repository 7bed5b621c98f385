#include "design/joint/network_initialisation.hpp"

#include <cmath>

#include "design/joint/data_split.hpp"

namespace stance::design::joint {

Eigen::VectorXd nguyen_widrow_parameters(const NetworkShape& shape, std::mt19937_64& rng) {
  const auto n = static_cast<Eigen::Index>(shape.inputs), h = static_cast<Eigen::Index>(shape.hidden),
             m = static_cast<Eigen::Index>(shape.outputs);
  Eigen::VectorXd p(static_cast<Eigen::Index>(shape.parameter_count()));
  const double magnitude = 0.7 * std::pow(static_cast<double>(h), 1.0 / static_cast<double>(n));
  Eigen::Index at = 0;
  for (Eigen::Index j = 0; j < h; ++j) {
    Eigen::VectorXd row(n);
    for (Eigen::Index i = 0; i < n; ++i) row[i] = uniform_symmetric(rng);
    const double norm = row.norm();
    // A zero row has no direction (probability ~2^-53n); give it the first axis.
    if (norm > 0.0) row *= magnitude / norm; else { row.setZero(); row[0] = magnitude; }
    p.segment(at, n) = row;
    at += n;
  }
  for (Eigen::Index j = 0; j < h; ++j) {
    const double w0 = p[j * n];
    const double sign = (w0 > 0.0) - (w0 < 0.0);
    const double spread = h == 1 ? 0.0 : -1.0 + 2.0 * static_cast<double>(j) / static_cast<double>(h - 1);
    p[at++] = magnitude * spread * sign;
  }
  for (Eigen::Index k = 0; k < m * h + m; ++k) p[at++] = uniform_symmetric(rng);
  return p;
}

}  // namespace stance::design::joint
