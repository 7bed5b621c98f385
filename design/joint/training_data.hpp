#pragma once
// The data a joint-feedback network learns from (seed 000, 000_cc065218b069bf0a.txt §II.D):
// one sample per posture, its nine joint-position errors as the input and its sixteen optimal
// excitations as the target. Stored one sample per column so a sample is contiguous.
#include <cstddef>

#include <Eigen/Core>

#include "control/feedforward_network.hpp"

namespace stance::design::joint {

struct TrainingData {
  Eigen::MatrixXd inputs;   // inputs x samples
  Eigen::MatrixXd targets;  // outputs x samples

  std::size_t samples() const { return static_cast<std::size_t>(inputs.cols()); }
};

// Throws std::invalid_argument naming what is wrong: no samples, no input or output rows,
// inputs and targets with different sample counts, or a value that is not finite (named by
// its row and sample). `what` names the data set in the message ("training data").
void check_training_data(const TrainingData& data, const char* what);

// MATLAB mapminmax's settings taken from the data: each row's [min, max] over the samples.
// A constant row has no range; as mapminmax does, it gets gain 1 (hi = lo + 2), so it maps to
// the constant -1 instead of dividing by zero. The data must pass check_training_data.
control::MinMaxMap min_max_of_rows(const Eigen::MatrixXd& rows, const char* what);

}  // namespace stance::design::joint
