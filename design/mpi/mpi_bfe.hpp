#pragma once
// A pagmo user-defined batch fitness evaluator (UDBFE, pagmo 2.18 bfe.hpp) that spreads a
// batch over the ranks of an MPI run (issue 12 §3), for `stance-design tune` on many machines.
//
// Rank 0 (the optimiser's process) splits a batch of decision vectors into contiguous shares,
// one per rank (mpi_wire::share_of), sends each worker its share, evaluates the first share
// itself, and places every fitness at its decision vector's index. Evaluations are
// independent calls of problem.fitness, so the returned fitness vector is, bit for bit, the
// serial one, and an evolution seeded alike is the same with 1, 2, 3 or N ranks — provided
// every rank builds the same problem, its fitness is a pure function of the decision vector,
// and the ranks run the same binary on the same kind of CPU and libraries (libm picks code
// paths per CPU).
//
// Workers call MpiBfe::serve(problem) and evaluate until rank 0 releases them
// (MpiSession::stop_workers, or rank 0's MpiSession destructor). A worker's exception is
// sent to rank 0, which throws MpiEvaluationError with the worker's rank, the decision
// vector's index in the batch and the message, after collecting every share, so the ranks
// stay in step and the program can end cleanly.
//
// Without an active MPI session of more than one rank (no mpirun, or -np 1), MpiBfe evaluates
// serially in the calling process.
#include <pagmo/bfe.hpp>
#include <pagmo/problem.hpp>
#include <pagmo/s11n.hpp>
#include <pagmo/types.hpp>

#include <cstddef>
#include <stdexcept>
#include <string>

namespace stance::design {

// An evaluation failed on some rank; what() names the rank, the index in the batch and the
// problem's own message.
class MpiEvaluationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class MpiBfe {
 public:
  // Rank 0: the fitnesses of the dvs.size() / problem.get_nx() decision vectors stored one
  // after another in `dvs`, in that order. Like pagmo::thread_bfe it evaluates copies of
  // `problem`, so the caller's fitness-evaluation counter is left to the algorithm.
  // Throws MpiEvaluationError (an evaluation failed), std::logic_error (called on a worker,
  // or after the workers were stopped), std::runtime_error (MPI failed).
  pagmo::vector_double operator()(const pagmo::problem& problem,
                                  const pagmo::vector_double& dvs) const;

  [[nodiscard]] std::string get_name() const { return "MPI batch fitness evaluator"; }
  [[nodiscard]] std::string get_extra_info() const;

  // A worker rank's loop: receives shares, evaluates them with `problem` (the same problem
  // rank 0 optimises), returns the fitnesses, until rank 0 releases it; returns how many
  // decision vectors it evaluated. A share whose dimensions differ from `problem`'s (the
  // ranks built different problems) or whose evaluation throws is answered with an error
  // for rank 0 and serving goes on. Throws std::logic_error on rank 0, without an active
  // session, or when called a second time.
  static std::size_t serve(const pagmo::problem& problem);

 private:
  // pagmo serialises an algorithm together with its bfe (checkpoints); there is no state.
  friend class boost::serialization::access;
  template <typename Archive>
  void serialize(Archive& /*archive*/, unsigned /*version*/) {}
};

class MpiSession;

// The evaluator `stance-design tune` uses on rank 0 (issue 12 §3): MpiBfe when the run has
// more than one rank, pagmo's thread bfe on every core otherwise. Both place each fitness by
// its decision vector's index, so either gives the serial result.
[[nodiscard]] pagmo::bfe batch_evaluator_for(const MpiSession& session);

}  // namespace stance::design

PAGMO_S11N_BFE_EXPORT_KEY(stance::design::MpiBfe)
