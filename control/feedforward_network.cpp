#include "control/feedforward_network.hpp"

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace stance::control {
namespace {

std::string size_text(Eigen::Index rows, Eigen::Index cols) {
  return std::to_string(rows) + "x" + std::to_string(cols);
}

void require_finite(const Eigen::Ref<const Eigen::MatrixXd>& m, const char* what) {
  if (!m.allFinite()) {
    throw std::invalid_argument(std::string("FeedforwardNetwork: ") + what +
                                " holds a value that is not finite");
  }
}

// Row-major flat vector (the network file's layout) into a rows x cols matrix.
Eigen::MatrixXd from_row_major(const std::vector<double>& v, std::size_t rows, std::size_t cols,
                               const char* what) {
  if (v.size() != rows * cols) {
    throw std::invalid_argument(std::string("FeedforwardNetwork: ") + what + " has " +
                                std::to_string(v.size()) + " values, the shape needs " +
                                std::to_string(rows * cols));
  }
  using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  return Eigen::Map<const RowMajor>(v.data(), static_cast<Eigen::Index>(rows),
                                    static_cast<Eigen::Index>(cols));
}

Eigen::VectorXd vector_of(const std::vector<double>& v) {
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

}  // namespace

MinMaxMap::MinMaxMap(Eigen::VectorXd lo, Eigen::VectorXd hi, const char* what)
    : lo_(std::move(lo)), hi_(std::move(hi)) {
  if (lo_.size() != hi_.size()) {
    throw std::invalid_argument(std::string("MinMaxMap (") + what + "): lo has " +
                                std::to_string(lo_.size()) + " elements, hi " +
                                std::to_string(hi_.size()));
  }
  for (Eigen::Index k = 0; k < lo_.size(); ++k) {
    if (!std::isfinite(lo_[k]) || !std::isfinite(hi_[k]) || !(lo_[k] < hi_[k])) {
      throw std::invalid_argument(std::string("MinMaxMap (") + what + "): element " +
                                  std::to_string(k) + " needs finite lo < hi, has lo = " +
                                  std::to_string(lo_[k]) + ", hi = " + std::to_string(hi_[k]));
    }
  }
  half_span_ = 0.5 * (hi_ - lo_);
}

void MinMaxMap::to_unit(const Eigen::Ref<const Eigen::VectorXd>& x,
                        Eigen::Ref<Eigen::VectorXd> out) const {
  out.array() = (x - lo_).array() / half_span_.array() - 1.0;
}

void MinMaxMap::from_unit(const Eigen::Ref<const Eigen::VectorXd>& u,
                          Eigen::Ref<Eigen::VectorXd> out) const {
  out.array() = lo_.array() + (u.array() + 1.0) * half_span_.array();
}

FeedforwardNetwork::FeedforwardNetwork(FeedforwardLayers layers, MinMaxMap input_map,
                                       MinMaxMap output_map)
    : layers_(std::move(layers)),
      input_map_(std::move(input_map)),
      output_map_(std::move(output_map)) {
  const FeedforwardLayers& l = layers_;
  const Eigen::Index n = l.hidden_weights.cols(), h = l.hidden_weights.rows(),
                     m = l.output_weights.rows();
  auto fail = [](const std::string& why) {
    throw std::invalid_argument("FeedforwardNetwork: " + why);
  };
  if (n == 0 || h == 0 || m == 0) fail("every layer needs at least one neuron");
  if (l.hidden_biases.size() != h) {
    fail("hidden weights are " + size_text(h, n) + " but there are " +
         std::to_string(l.hidden_biases.size()) + " hidden biases");
  }
  if (l.output_weights.cols() != h) {
    fail("output weights are " + size_text(m, l.output_weights.cols()) +
         " but the hidden layer has " + std::to_string(h) + " neurons");
  }
  if (l.output_biases.size() != m) {
    fail("output weights are " + size_text(m, h) + " but there are " +
         std::to_string(l.output_biases.size()) + " output biases");
  }
  if (static_cast<Eigen::Index>(input_map_.size()) != n) {
    fail("the input normalisation has " + std::to_string(input_map_.size()) +
         " elements, the network " + std::to_string(n) + " inputs");
  }
  if (static_cast<Eigen::Index>(output_map_.size()) != m) {
    fail("the output normalisation has " + std::to_string(output_map_.size()) +
         " elements, the network " + std::to_string(m) + " outputs");
  }
  require_finite(l.hidden_weights, "hidden weights");
  require_finite(l.hidden_biases, "hidden biases");
  require_finite(l.output_weights, "output weights");
  require_finite(l.output_biases, "output biases");
  input_unit_.setZero(n);
  hidden_.setZero(h);
  output_unit_.setZero(m);
  output_raw_.setZero(m);
  output_.setZero(m);
}

FeedforwardNetwork FeedforwardNetwork::from_config(const config::JointNetwork& net) {
  FeedforwardLayers layers{
      from_row_major(net.hidden_weights, net.hidden, net.inputs, "hidden_layer.weights"),
      vector_of(net.hidden_biases),
      from_row_major(net.output_weights, net.outputs, net.hidden, "output_layer.weights"),
      vector_of(net.output_biases)};
  return FeedforwardNetwork(
      std::move(layers), MinMaxMap(vector_of(net.input_lo), vector_of(net.input_hi), "input"),
      MinMaxMap(vector_of(net.output_lo), vector_of(net.output_hi), "output"));
}

const Eigen::VectorXd& FeedforwardNetwork::forward(std::span<const double> input) {
  if (input.size() != inputs()) {
    throw std::invalid_argument("FeedforwardNetwork::forward: " + std::to_string(input.size()) +
                                " inputs given, the network has " + std::to_string(inputs()));
  }
  const Eigen::Map<const Eigen::VectorXd> x(input.data(), static_cast<Eigen::Index>(input.size()));
  input_map_.to_unit(x, input_unit_);
  hidden_.noalias() = layers_.hidden_weights * input_unit_;
  hidden_ = (hidden_ + layers_.hidden_biases).array().tanh().matrix();
  output_unit_.noalias() = layers_.output_weights * hidden_;
  output_unit_ += layers_.output_biases;
  output_map_.from_unit(output_unit_, output_raw_);
  // Excitation is a 0-1 command (seed 000 §II.A); the linear output layer can overshoot it.
  output_ = output_raw_.cwiseMax(0.0).cwiseMin(1.0);
  return output_;
}

std::size_t FeedforwardNetwork::parameter_count() const {
  return hidden() * (inputs() + 1) + outputs() * (hidden() + 1);
}

Eigen::VectorXd FeedforwardNetwork::parameters() const {
  Eigen::VectorXd p(static_cast<Eigen::Index>(parameter_count()));
  Eigen::Index at = 0;
  auto put_rows = [&](const Eigen::MatrixXd& w) {
    for (Eigen::Index r = 0; r < w.rows(); ++r) {
      p.segment(at, w.cols()) = w.row(r).transpose();
      at += w.cols();
    }
  };
  auto put = [&](const Eigen::VectorXd& b) {
    p.segment(at, b.size()) = b;
    at += b.size();
  };
  put_rows(layers_.hidden_weights);
  put(layers_.hidden_biases);
  put_rows(layers_.output_weights);
  put(layers_.output_biases);
  return p;
}

void FeedforwardNetwork::set_parameters(const Eigen::Ref<const Eigen::VectorXd>& p) {
  if (static_cast<std::size_t>(p.size()) != parameter_count()) {
    throw std::invalid_argument("FeedforwardNetwork::set_parameters: " + std::to_string(p.size()) +
                                " values given, the network has " +
                                std::to_string(parameter_count()) + " weights and biases");
  }
  require_finite(p, "the parameter vector");
  Eigen::Index at = 0;
  auto take_rows = [&](Eigen::MatrixXd& w) {
    for (Eigen::Index r = 0; r < w.rows(); ++r) {
      w.row(r) = p.segment(at, w.cols()).transpose();
      at += w.cols();
    }
  };
  auto take = [&](Eigen::VectorXd& b) {
    b = p.segment(at, b.size());
    at += b.size();
  };
  take_rows(layers_.hidden_weights);
  take(layers_.hidden_biases);
  take_rows(layers_.output_weights);
  take(layers_.output_biases);
}

}  // namespace stance::control
