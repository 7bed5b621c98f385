#include "design/joint/network_training.hpp"

#include <algorithm>
#include <limits>
#include <memory>
#include <stdexcept>
#include <utility>
#include <vector>

#include <ceres/ceres.h>

#include "design/joint/fit_statistics.hpp"
#include "design/joint/network_initialisation.hpp"
#include "design/joint/network_residual.hpp"

namespace stance::design::joint {
namespace {

// One training sample's normalised residuals, all parameters in one block (the flat order).
class SampleResidual final : public ceres::CostFunction {
 public:
  SampleResidual(NetworkShape shape, const double* input_unit, const double* target_unit)
      : shape_(shape), input_unit_(input_unit), target_unit_(target_unit) {
    set_num_residuals(static_cast<int>(shape.outputs));
    mutable_parameter_block_sizes()->push_back(static_cast<int>(shape.parameter_count()));
  }
  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override {
    // Ceres evaluates on one thread here (num_threads = 1), but a local buffer keeps Evaluate
    // re-entrant; 22 doubles on the stack for seed 000's size.
    std::vector<double> hidden(shape_.hidden);
    network_residual(shape_, parameters[0], input_unit_, target_unit_, residuals,
                     jacobians != nullptr ? jacobians[0] : nullptr, hidden.data());
    return true;
  }

 private:
  NetworkShape shape_;
  const double* input_unit_;
  const double* target_unit_;
};

control::FeedforwardNetwork make_network(const NetworkShape& shape, const Eigen::VectorXd& p,
                                         control::MinMaxMap input_map, control::MinMaxMap output_map) {
  const auto n = static_cast<Eigen::Index>(shape.inputs), h = static_cast<Eigen::Index>(shape.hidden),
             m = static_cast<Eigen::Index>(shape.outputs);
  control::FeedforwardLayers layers{Eigen::MatrixXd::Zero(h, n), Eigen::VectorXd::Zero(h),
                                    Eigen::MatrixXd::Zero(m, h), Eigen::VectorXd::Zero(m)};
  control::FeedforwardNetwork net(std::move(layers), std::move(input_map), std::move(output_map));
  net.set_parameters(p);
  return net;
}

// Watches each accepted step: records the history, keeps the best-validation weights, and ends
// the solve on the epoch cap, the validation rule or the MSE goal.
class EarlyStopping final : public ceres::IterationCallback {
 public:
  EarlyStopping(const TrainingOptions& options, const TrainingData& data, const DataSplit& split,
                control::FeedforwardNetwork& scratch, const Eigen::VectorXd& parameters,
                double residual_count)
      : options_(options), data_(data), split_(split), scratch_(scratch),
        parameters_(parameters), residual_count_(residual_count) {}

  ceres::CallbackReturnType operator()(const ceres::IterationSummary& summary) override {
    if (summary.iteration != 0 && !summary.step_is_successful) return ceres::SOLVER_CONTINUE;
    // Ceres' cost is 1/2 sum r^2 over the training residuals.
    record(2.0 * summary.cost / residual_count_);
    const EpochRecord& now = history.back();
    if (now.epoch >= options_.max_epochs) return finish(TrainingStop::epoch_cap);
    if (options_.mse_goal > 0.0 && now.training_mse <= options_.mse_goal) {
      return finish(TrainingStop::mse_goal);
    }
    if (failures >= options_.max_validation_failures) return finish(TrainingStop::validation_failures);
    return ceres::SOLVER_CONTINUE;
  }

  std::vector<EpochRecord> history;
  Eigen::VectorXd best_parameters;
  std::size_t best_epoch = 0;
  std::size_t failures = 0;
  bool stopped = false;
  TrainingStop stop = TrainingStop::solver_stopped;

 private:
  void record(double training_mse) {
    scratch_.set_parameters(parameters_);
    EpochRecord r;
    r.epoch = history.size();
    r.training_mse = training_mse;
    r.testing_mse = normalised_mse(scratch_, data_, split_.testing);
    r.validation_mse = normalised_mse(scratch_, data_, split_.validation);
    if (history.empty() || r.validation_mse < history[best_epoch].validation_mse) {
      best_epoch = r.epoch;
      best_parameters = parameters_;
      failures = 0;
    } else if (r.validation_mse > history[best_epoch].validation_mse) {
      ++failures;
    }
    history.push_back(r);
  }
  ceres::CallbackReturnType finish(TrainingStop why) {
    stopped = true;
    stop = why;
    return ceres::SOLVER_TERMINATE_SUCCESSFULLY;
  }

  const TrainingOptions& options_;
  const TrainingData& data_;
  const DataSplit& split_;
  control::FeedforwardNetwork& scratch_;
  const Eigen::VectorXd& parameters_;
  double residual_count_;
};

}  // namespace

const char* to_string(TrainingStop stop) {
  switch (stop) {
    case TrainingStop::epoch_cap: return "epoch cap";
    case TrainingStop::validation_failures: return "validation error rose for the allowed epochs";
    case TrainingStop::mse_goal: return "training MSE goal reached";
    case TrainingStop::solver_stopped: return "the solver ended the solve (see its report)";
  }
  return "unknown";
}

TrainingResult train_network(const TrainingData& data, const TrainingOptions& options) {
  check_training_data(data, "the training data");
  if (options.hidden == 0) throw std::invalid_argument("TrainingOptions.hidden must be at least 1");
  if (options.max_validation_failures == 0) {
    throw std::invalid_argument("TrainingOptions.max_validation_failures must be at least 1");
  }
  const NetworkShape shape{static_cast<std::size_t>(data.inputs.rows()), options.hidden,
                           static_cast<std::size_t>(data.targets.rows())};
  std::mt19937_64 rng(options.seed);
  DataSplit split = split_samples(data.samples(), rng);
  Eigen::VectorXd parameters = nguyen_widrow_parameters(shape, rng);

  control::MinMaxMap input_map = min_max_of_rows(data.inputs, "input");
  control::MinMaxMap output_map = min_max_of_rows(data.targets, "output");
  Eigen::MatrixXd input_unit(data.inputs.rows(), data.inputs.cols());
  Eigen::MatrixXd target_unit(data.targets.rows(), data.targets.cols());
  for (Eigen::Index s = 0; s < data.inputs.cols(); ++s) {
    input_map.to_unit(data.inputs.col(s), input_unit.col(s));
    output_map.to_unit(data.targets.col(s), target_unit.col(s));
  }
  control::FeedforwardNetwork scratch = make_network(shape, parameters, input_map, output_map);

  ceres::Problem problem;
  for (std::size_t s : split.training) {
    const auto c = static_cast<Eigen::Index>(s);
    problem.AddResidualBlock(new SampleResidual(shape, input_unit.col(c).data(), target_unit.col(c).data()),
                             nullptr, parameters.data());
  }
  const double residual_count = static_cast<double>(split.training.size() * shape.outputs);
  EarlyStopping watch(options, data, split, scratch, parameters, residual_count);

  ceres::Solver::Options solver;
  solver.minimizer_type = ceres::TRUST_REGION;
  solver.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  solver.linear_solver_type = ceres::DENSE_NORMAL_CHOLESKY;
  solver.num_threads = 1;
  solver.initial_trust_region_radius = 1e3;  // mu = 1e-3, trainlm's initial mu
  // Only the epoch cap, the validation rule and the goal end training, as in trainlm; Ceres'
  // cost and step tolerances would stop it on a plateau. Its gradient tolerance and the
  // trust-region floor (mu beyond 1e32, trainlm's mu_max) remain as genuine convergence.
  solver.function_tolerance = 0.0;
  solver.parameter_tolerance = 0.0;
  // Rejected steps do not count as epochs; this bounds them (mu would overflow long before).
  solver.max_num_iterations =
      static_cast<int>(std::min<std::size_t>(options.max_epochs * 20 + 100, std::numeric_limits<int>::max()));
  solver.update_state_every_iteration = true;  // the callback reads `parameters`
  solver.callbacks.push_back(&watch);
  solver.logging_type = ceres::SILENT;
  solver.minimizer_progress_to_stdout = false;

  ceres::Solver::Summary summary;
  if (options.max_epochs == 0) {
    // No step allowed: the initial weights, evaluated as epoch 0.
    ceres::IterationSummary initial;
    double cost = 0.0;
    problem.Evaluate(ceres::Problem::EvaluateOptions(), &cost, nullptr, nullptr, nullptr);
    initial.cost = cost;
    watch(initial);
  } else {
    ceres::Solve(solver, &problem, &summary);
  }
  if (watch.history.empty()) throw std::logic_error("train_network: Ceres ran no iteration");

  TrainingResult result{make_network(shape, watch.best_parameters, input_map, output_map),
                        std::move(split), std::move(watch.history), watch.best_epoch,
                        watch.stopped ? watch.stop : TrainingStop::solver_stopped,
                        options.max_epochs == 0 ? std::string("no epochs requested")
                                                : summary.BriefReport()};
  return result;
}

}  // namespace stance::design::joint
