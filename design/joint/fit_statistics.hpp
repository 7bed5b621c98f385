#pragma once
// How well a trained network fits a set of samples: the normalised mean squared error training
// minimises, and the columns of seed 000's Table IV (000_cc065218b069bf0a.txt, "ANN results").
// Predictions are the network's unclamped output (FeedforwardNetwork::unclamped_output(), what
// MATLAB's network returns; the [0, 1] clamp is the controller's, not the fit's).
#include <cstddef>
#include <span>

#include "control/feedforward_network.hpp"
#include "design/joint/data_split.hpp"
#include "design/joint/training_data.hpp"

namespace stance::design::joint {

// Mean over the samples and outputs of (to_unit(prediction) - to_unit(target))^2, both through
// the network's output map: MATLAB's 'mse' performance on normalised outputs. 0 samples -> 0.
// Throws std::invalid_argument if the data's sizes differ from the network's or an index is
// out of range.
double normalised_mse(control::FeedforwardNetwork& network, const TrainingData& data,
                      std::span<const std::size_t> samples);

// One row of Table IV, all outputs of all samples pooled, in de-normalised (excitation) units.
// Table IV's "Mean Error ± S.D." (0.03 ± 0.04 with mean outputs ~0.4) is read as the absolute
// error: a least-squares fit with biases has a signed mean error near 0, and an SD above the
// mean fits |e|. The signed error is kept too. SDs are MATLAB's std (N - 1).
struct SetStatistics {
  std::size_t samples = 0;
  std::size_t values = 0;          // samples x outputs
  double mean_target = 0.0;
  double mean_prediction = 0.0;    // Table IV's "Mean Output"
  double mean_abs_error = 0.0;     // Table IV's "Mean Error"
  double sd_abs_error = 0.0;       // Table IV's "S.D."
  double mean_error = 0.0;         // prediction - target, signed
  double sd_error = 0.0;
  double correlation = 0.0;        // Pearson R of (target, prediction); NaN if either is constant
};

// Throws std::invalid_argument for no samples, sizes that differ from the network's, or an index
// out of range.
SetStatistics fit_statistics(control::FeedforwardNetwork& network, const TrainingData& data,
                             std::span<const std::size_t> samples);
// Every sample of `data` (seed 000's 500 "random posture" set).
SetStatistics fit_statistics(control::FeedforwardNetwork& network, const TrainingData& data);

// Table IV: the three sets of the split and, when given, the extra (random-posture) set.
struct NetworkStatistics {
  SetStatistics training, testing, validation, extra;
  bool has_extra = false;
};
NetworkStatistics table_iv_statistics(control::FeedforwardNetwork& network, const TrainingData& data,
                                      const DataSplit& split, const TrainingData* extra);

}  // namespace stance::design::joint
