#pragma once
// Seed 000's (000_cc065218b069bf0a.txt §II.D) static three-layer feed-forward network: inputs
// and outputs min-max normalised to [-1, 1], one hidden layer. The seed built it with MATLAB's
// Neural Network Toolbox and does not name the activations; MATLAB feedforwardnet's defaults
// are used, tansig (= tanh) in the hidden layer and purelin (linear) at the output:
//   x_n = to_unit(x)                      (input map, mapminmax)
//   h   = tanh(W1 x_n + b1)               (hidden x inputs weights)
//   y_n = W2 h + b2                       (outputs x hidden weights)
//   y   = clamp(from_unit(y_n), 0, 1)     (output map, then excitation bounds)
// Sizes come from the weights: 9-22-16 for seed 000 (588 parameters, as §IV says), any n-h-m.
// Pure; forward() allocates nothing, so the control tick may call it.
#include <Eigen/Core>
#include <cstddef>
#include <span>

#include "config/profile.hpp"

namespace stance::control {

// MATLAB mapminmax with its defaults: each element's [lo, hi] maps linearly onto [-1, 1]:
//   to_unit(x) = 2 (x - lo) / (hi - lo) - 1,  from_unit(u) = lo + (u + 1) (hi - lo) / 2.
// Values outside [lo, hi] extrapolate linearly (mapminmax does not clamp either).
class MinMaxMap {
 public:
  // Throws std::invalid_argument unless lo and hi have the same size and every lo < hi is
  // finite. `what` names the map in the message ("input", "output").
  MinMaxMap(Eigen::VectorXd lo, Eigen::VectorXd hi, const char* what);

  std::size_t size() const { return static_cast<std::size_t>(lo_.size()); }
  const Eigen::VectorXd& lo() const { return lo_; }
  const Eigen::VectorXd& hi() const { return hi_; }
  // Allocation-free when `out` is already sized (it must be: out.size() == size()).
  void to_unit(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> out) const;
  void from_unit(const Eigen::Ref<const Eigen::VectorXd>& u, Eigen::Ref<Eigen::VectorXd> out) const;

 private:
  Eigen::VectorXd lo_, hi_, half_span_;
};

struct FeedforwardLayers {
  Eigen::MatrixXd hidden_weights;  // hidden x inputs
  Eigen::VectorXd hidden_biases;   // hidden
  Eigen::MatrixXd output_weights;  // outputs x hidden
  Eigen::VectorXd output_biases;   // outputs
};

class FeedforwardNetwork {
 public:
  // Throws std::invalid_argument naming the mismatch when the layers' sizes disagree with each
  // other or with the maps, or a weight or bias is not finite.
  FeedforwardNetwork(FeedforwardLayers layers, MinMaxMap input_map, MinMaxMap output_map);
  // The network a file holds (config/joint_network_file.hpp; already checked at load).
  static FeedforwardNetwork from_config(const config::JointNetwork& net);

  std::size_t inputs() const { return static_cast<std::size_t>(layers_.hidden_weights.cols()); }
  std::size_t hidden() const { return static_cast<std::size_t>(layers_.hidden_weights.rows()); }
  std::size_t outputs() const { return static_cast<std::size_t>(layers_.output_weights.rows()); }

  // One pass; the reference stays valid until the next call. Throws std::invalid_argument if
  // input.size() != inputs() (a programming error, not a runtime condition). Allocation-free.
  const Eigen::VectorXd& forward(std::span<const double> input);
  // The last pass's output before the [0, 1] clamp (what a training tool compares against).
  const Eigen::VectorXd& unclamped_output() const { return output_raw_; }

  // Weights and biases as one flat vector, in the order of the network file and its checksum:
  //   hidden weights row by row (hidden x inputs), hidden biases, output weights row by row
  //   (outputs x hidden), output biases.  Length parameter_count() = h (n + 1) + m (h + 1).
  std::size_t parameter_count() const;
  Eigen::VectorXd parameters() const;
  // Replaces every weight and bias from `p` (same order); throws std::invalid_argument on a
  // wrong length or a non-finite value, leaving the network unchanged.
  void set_parameters(const Eigen::Ref<const Eigen::VectorXd>& p);

  const FeedforwardLayers& layers() const { return layers_; }
  const MinMaxMap& input_map() const { return input_map_; }
  const MinMaxMap& output_map() const { return output_map_; }

 private:
  FeedforwardLayers layers_;
  MinMaxMap input_map_;
  MinMaxMap output_map_;
  // Work vectors sized once at construction; forward() only overwrites them.
  Eigen::VectorXd input_unit_, hidden_, output_unit_, output_raw_, output_;
};

}  // namespace stance::control
