#pragma once
// Seed 000's network training (000_cc065218b069bf0a.txt §II.D): a three-layer n-h-m network
// (9-22-16 there), inputs and outputs normalised to [-1, 1] by min-max maps taken from the data
// (MATLAB mapminmax), Levenberg-Marquardt on the training set's mean squared error, a random
// 70 % / 20 % / 10 % training / testing / validation split, at most 10000 epochs, and an early
// stop after 250 consecutive epochs without a better validation error.
//
// The solver is Ceres' Levenberg-Marquardt (one residual block per training sample, the analytic
// Jacobian of network_residual.hpp, J^T J + mu D factored densely as MATLAB's trainlm does).
// An epoch is one accepted LM step: trainlm's epoch raises mu until a step lowers the error,
// and Ceres' rejected steps are that inner loop, so they do not count (a rejected step leaves
// the weights, and so the validation error, unchanged). After each epoch a Ceres
// IterationCallback evaluates the validation MSE, keeps the best weights and counts the epochs
// since the last improvement as trainlm's val_fail does (an equal error neither counts nor
// resets). The returned network holds the best-validation weights.
//
// Determinism: one std::mt19937_64 seeded with `seed` draws the split, then the initial weights
// (network_initialisation.hpp); Ceres runs on one thread. Same data and options, same weights bit
// for bit.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "control/feedforward_network.hpp"
#include "design/joint/data_split.hpp"
#include "design/joint/training_data.hpp"

namespace stance::design::joint {

struct TrainingOptions {
  std::size_t hidden = 22;                     // seed 000's hidden layer
  std::uint64_t seed = 0;                      // split and initial weights
  std::size_t max_epochs = 10000;              // seed 000's cap
  std::size_t max_validation_failures = 250;   // seed 000's early stop
  double mse_goal = 0.0;                       // stop once training MSE <= goal (trainlm's goal; 0 = off)
};

struct EpochRecord {
  std::size_t epoch = 0;  // 0 = the initial weights
  double training_mse = 0.0, testing_mse = 0.0, validation_mse = 0.0;  // normalised units
};

enum class TrainingStop {
  epoch_cap,            // max_epochs accepted steps
  validation_failures,  // max_validation_failures epochs without a better validation error
  mse_goal,             // training MSE reached mse_goal
  solver_stopped,       // Ceres ended the solve itself (gradient tolerance, mu at its limit, or a
                        // numerical failure: solver_report says which)
};
const char* to_string(TrainingStop stop);

struct TrainingResult {
  control::FeedforwardNetwork network;  // best-validation weights, the data's min-max maps
  DataSplit split;
  std::vector<EpochRecord> history;     // one record per epoch, epoch 0 first
  std::size_t best_epoch = 0;           // the history entry whose weights `network` holds
  TrainingStop stop = TrainingStop::epoch_cap;
  std::string solver_report;            // Ceres' one-line summary
};

// Throws std::invalid_argument naming what is wrong: data refused by check_training_data, fewer
// than kMinimumSamples samples, hidden = 0, or max_validation_failures = 0.
TrainingResult train_network(const TrainingData& data, const TrainingOptions& options);

}  // namespace stance::design::joint
