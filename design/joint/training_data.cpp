#include "design/joint/training_data.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace stance::design::joint {
namespace {

void require_finite(const Eigen::MatrixXd& m, const std::string& what, const char* row_name) {
  for (Eigen::Index s = 0; s < m.cols(); ++s) {
    for (Eigen::Index r = 0; r < m.rows(); ++r) {
      if (!std::isfinite(m(r, s))) {
        throw std::invalid_argument(what + ": " + row_name + " " + std::to_string(r) +
                                    " of sample " + std::to_string(s) + " is not finite (" +
                                    std::to_string(m(r, s)) + ")");
      }
    }
  }
}

}  // namespace

void check_training_data(const TrainingData& data, const char* what) {
  const std::string name(what);
  if (data.inputs.cols() == 0 || data.targets.cols() == 0) {
    throw std::invalid_argument(name + " is empty: it holds " + std::to_string(data.inputs.cols()) +
                                " input samples and " + std::to_string(data.targets.cols()) +
                                " target samples");
  }
  if (data.inputs.rows() == 0 || data.targets.rows() == 0) {
    throw std::invalid_argument(name + " has " + std::to_string(data.inputs.rows()) + " inputs and " +
                                std::to_string(data.targets.rows()) +
                                " outputs per sample; a network needs at least one of each");
  }
  if (data.inputs.cols() != data.targets.cols()) {
    throw std::invalid_argument(name + " has " + std::to_string(data.inputs.cols()) +
                                " input samples but " + std::to_string(data.targets.cols()) +
                                " target samples");
  }
  require_finite(data.inputs, name, "input");
  require_finite(data.targets, name, "target");
}

control::MinMaxMap min_max_of_rows(const Eigen::MatrixXd& rows, const char* what) {
  Eigen::VectorXd lo = rows.rowwise().minCoeff();
  Eigen::VectorXd hi = rows.rowwise().maxCoeff();
  for (Eigen::Index r = 0; r < lo.size(); ++r) {
    if (!(lo[r] < hi[r])) hi[r] = lo[r] + 2.0;  // mapminmax's gain 1 for a constant row
  }
  return control::MinMaxMap(std::move(lo), std::move(hi), what);
}

}  // namespace stance::design::joint
