#pragma once
// Batch fitness evaluators (pagmo UDBFEs) for the tune: the algorithm on rank 0 hands a batch
// of decision vectors to a bfe and gets the fitness vector back. ThreadPoolBfe runs the batch
// on N std::threads, each on its own copy of the problem, and puts every result at its
// decision vector's index, so the answer does not depend on N. The MPI evaluator
// (design/mpi/, class MpiBfe) satisfies the same interface; the evolution loop takes any
// pagmo::bfe. LoggingBfe wraps another bfe and records every evaluation in order for the
// convergence CSV and the checkpoint.
#include <atomic>
#include <cstddef>
#include <memory>
#include <stdexcept>
#include <vector>

#include <pagmo/bfe.hpp>
#include <pagmo/problem.hpp>

namespace stance::design {

// Thrown out of a batch (and so out of the algorithm's evolve) when a stop was requested.
class TuneInterrupted : public std::runtime_error {
 public:
  TuneInterrupted() : std::runtime_error("tune interrupted") {}
};

class ThreadPoolBfe {
 public:
  ThreadPoolBfe() = default;
  // threads = 0: one per hardware thread. `stop` (may be null) is read before each
  // evaluation: once true, the batch is abandoned with TuneInterrupted.
  explicit ThreadPoolBfe(std::size_t threads, const std::atomic<bool>* stop = nullptr);
  pagmo::vector_double operator()(const pagmo::problem& p, const pagmo::vector_double& dvs) const;
  std::string get_name() const { return "stance thread-pool bfe"; }
  std::size_t threads() const { return threads_; }

 private:
  std::size_t threads_ = 1;
  const std::atomic<bool>* stop_ = nullptr;
};

struct EvaluationLog {
  std::vector<pagmo::vector_double> x;  // every evaluated decision vector, in order
  std::vector<double> f;                // its (single-objective) fitness
};

// Records every evaluation. With a `replay` log (a checkpoint's), the first batches are
// answered from it instead of simulated: the algorithm re-runs from generation 0 on the same
// seed, asks for exactly the logged decision vectors (checked bit for bit) and so reaches the
// checkpoint's state exactly; then evaluation goes live. (pagmo 2.18's serialisation of
// pso_gen does not keep its velocities, so saving the algorithm would not resume exactly.)
class LoggingBfe {
 public:
  LoggingBfe() = default;
  LoggingBfe(pagmo::bfe inner, std::shared_ptr<EvaluationLog> log,
             std::shared_ptr<const EvaluationLog> replay = nullptr)
      : inner_(std::make_shared<pagmo::bfe>(std::move(inner))), log_(std::move(log)),
        replay_(std::move(replay)) {}
  // Throws std::runtime_error if a replayed batch is not the logged one.
  pagmo::vector_double operator()(const pagmo::problem& p, const pagmo::vector_double& dvs) const;
  std::string get_name() const { return "logging bfe"; }

 private:
  std::shared_ptr<pagmo::bfe> inner_;
  std::shared_ptr<EvaluationLog> log_;
  std::shared_ptr<const EvaluationLog> replay_;
};

}  // namespace stance::design
