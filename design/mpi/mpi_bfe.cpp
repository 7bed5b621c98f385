#include "design/mpi/mpi_bfe.hpp"

#include <mpi.h>
#include <pagmo/batch_evaluators/thread_bfe.hpp>

#include <algorithm>
#include <climits>
#include <mutex>
#include <vector>

#include "design/mpi/mpi_session.hpp"
#include "design/mpi/mpi_wire.hpp"

PAGMO_S11N_BFE_IMPLEMENT(stance::design::MpiBfe)

namespace stance::design {
namespace {

using mpi_wire::Command;

// Evaluates `count` decision vectors of `nx` values at `dvs` into `count * nf` values at `out`.
// Returns "" or the first failure as "rank R, decision vector I of the batch: message", where
// I = first_index + the vector's place in this share.
std::string evaluate_share(const pagmo::problem& problem, const double* dvs, std::size_t count,
                           std::size_t nx, std::size_t nf, std::size_t first_index, int rank,
                           double* out) {
  std::size_t i = 0;
  const auto failure = [&](const std::string& message) {
    return "rank " + std::to_string(rank) + ", decision vector " +
           std::to_string(first_index + i) + " of the batch: " + message;
  };
  try {
    pagmo::vector_double x(nx);
    for (; i < count; ++i) {
      std::copy_n(dvs + i * nx, nx, x.begin());
      const pagmo::vector_double f = problem.fitness(x);  // pagmo checks f.size() == nf
      std::copy_n(f.begin(), nf, out + i * nf);
    }
  } catch (const std::exception& error) {
    return failure(error.what());
  } catch (...) {
    return failure("an exception that is not a std::exception");
  }
  return "";
}

int as_mpi_count(std::size_t values, const char* what) {
  if (values > static_cast<std::size_t>(INT_MAX)) {
    throw std::runtime_error(std::string("MPI: a share of ") + std::to_string(values) + " " +
                             what + " is more than one message can carry; use a smaller batch");
  }
  return static_cast<int>(values);
}

std::size_t as_size(long long value) { return static_cast<std::size_t>(std::max(value, 0LL)); }

}  // namespace

pagmo::vector_double MpiBfe::operator()(const pagmo::problem& problem,
                                        const pagmo::vector_double& dvs) const {
  const std::size_t nx = problem.get_nx();
  const std::size_t nf = problem.get_nf();
  if (nx == 0 || dvs.size() % nx != 0) {
    throw std::invalid_argument("MpiBfe: " + std::to_string(dvs.size()) +
                                " decision-vector values are not a whole number of vectors of " +
                                std::to_string(nx));
  }
  const std::size_t count = dvs.size() / nx;
  MpiSession* session = MpiSession::current();
  if (session != nullptr && !session->is_root()) {
    throw std::logic_error("MpiBfe evaluates batches on rank 0; rank " +
                           std::to_string(session->rank()) + " calls MpiBfe::serve");
  }
  const bool distributed = session != nullptr && session->active() && session->size() > 1;
  pagmo::vector_double fitnesses(count * nf);
  if (count == 0) {
    return fitnesses;
  }
  const int size = distributed ? session->size() : 1;
  std::unique_lock<std::mutex> exchange(mpi_wire::exchange_mutex(), std::defer_lock);
  if (distributed) {
    exchange.lock();
    if (session->workers_stopped()) {
      throw std::logic_error(
          "MpiBfe: the workers were already stopped (MpiSession::stop_workers)");
    }
  }

  // Send every worker its share before evaluating ours: a message larger than MPI's eager
  // limit moves only while the sender is inside MPI.
  std::vector<MPI_Request> sends;
  for (int worker = 1; worker < size; ++worker) {
    const mpi_wire::Share share = mpi_wire::share_of(count, size, worker);
    const std::size_t n = share.end - share.begin;
    if (n == 0) {
      continue;
    }
    mpi_wire::send_command(worker, Command{mpi_wire::kBatch, static_cast<long long>(n),
                                           static_cast<long long>(nx),
                                           static_cast<long long>(nf),
                                           static_cast<long long>(share.begin)});
    MPI_Request request = MPI_REQUEST_NULL;
    mpi_wire::check(MPI_Isend(dvs.data() + share.begin * nx, as_mpi_count(n * nx, "values"),
                              MPI_DOUBLE, worker, mpi_wire::kTagDecisionVectors, MPI_COMM_WORLD,
                              &request),
                    "MPI_Isend (decision vectors)");
    sends.push_back(request);
  }
  for (MPI_Request& request : sends) {
    mpi_wire::wait_for(request);
  }

  const mpi_wire::Share own = mpi_wire::share_of(count, size, 0);
  const pagmo::problem own_problem(problem);  // a copy, as pagmo::thread_bfe does
  std::string first_error = evaluate_share(own_problem, dvs.data(), own.end - own.begin, nx, nf,
                                           own.begin, 0, fitnesses.data());

  // Collect in rank order, so the error reported (the lowest rank's, which holds the lowest
  // indices) is the same on every run.
  for (int worker = 1; worker < size; ++worker) {
    const mpi_wire::Share share = mpi_wire::share_of(count, size, worker);
    const std::size_t n = share.end - share.begin;
    if (n == 0) {
      continue;
    }
    const MPI_Status reply = mpi_wire::wait_for_message(worker, MPI_ANY_TAG);
    if (reply.MPI_TAG == mpi_wire::kTagError) {
      const std::string message = mpi_wire::receive_error(reply);
      if (first_error.empty()) {
        first_error = message;
      }
      continue;
    }
    int values = 0;
    mpi_wire::check(MPI_Get_count(&reply, MPI_DOUBLE, &values), "MPI_Get_count (fitness)");
    std::vector<double> received(as_size(values));
    mpi_wire::check(MPI_Recv(received.data(), values, MPI_DOUBLE, worker, reply.MPI_TAG,
                             MPI_COMM_WORLD, MPI_STATUS_IGNORE),
                    "MPI_Recv (fitness)");
    if (reply.MPI_TAG != mpi_wire::kTagFitness || received.size() != n * nf) {
      if (first_error.empty()) {
        first_error = "rank " + std::to_string(worker) + " answered a share of " +
                      std::to_string(n) + " decision vectors with " +
                      std::to_string(received.size()) + " values (tag " +
                      std::to_string(reply.MPI_TAG) + "); expected " + std::to_string(n * nf);
      }
      continue;
    }
    std::copy(received.begin(), received.end(), fitnesses.begin() + share.begin * nf);
  }
  if (!first_error.empty()) {
    throw MpiEvaluationError("MPI batch evaluation failed: " + first_error);
  }
  return fitnesses;
}

std::string MpiBfe::get_extra_info() const {
  const MpiSession* session = MpiSession::current();
  const int ranks = session != nullptr && session->active() ? session->size() : 1;
  return "\tRanks: " + std::to_string(ranks) + (ranks > 1 ? "" : " (evaluates serially)") + "\n";
}

pagmo::bfe batch_evaluator_for(const MpiSession& session) {
  if (session.active() && session.size() > 1) {
    return pagmo::bfe{MpiBfe{}};
  }
  return pagmo::bfe{pagmo::thread_bfe{}};
}

std::size_t MpiBfe::serve(const pagmo::problem& problem) {
  MpiSession* session = MpiSession::current();
  if (session == nullptr || !session->active()) {
    throw std::logic_error("MpiBfe::serve runs on the worker ranks of an MPI run (mpirun)");
  }
  if (session->is_root()) {
    throw std::logic_error("MpiBfe::serve runs on worker ranks; rank 0 evaluates with MpiBfe");
  }
  if (session->released()) {
    throw std::logic_error("MpiBfe::serve: rank 0 already released rank " +
                           std::to_string(session->rank()));
  }
  const int rank = session->rank();
  const auto nx = static_cast<long long>(problem.get_nx());
  const auto nf = static_cast<long long>(problem.get_nf());
  std::size_t evaluated = 0;
  std::vector<double> dvs;
  std::vector<double> fitnesses;
  for (;;) {
    const Command command = mpi_wire::receive_command();
    if (command.kind == mpi_wire::kStop) {
      session->mark_released();
      return evaluated;
    }
    if (command.kind != mpi_wire::kBatch) {
      throw std::runtime_error("MpiBfe::serve: rank " + std::to_string(rank) +
                               " got an unknown command " + std::to_string(command.kind));
    }
    const MPI_Status probed = mpi_wire::wait_for_message(0, mpi_wire::kTagDecisionVectors);
    int values = 0;
    mpi_wire::check(MPI_Get_count(&probed, MPI_DOUBLE, &values),
                    "MPI_Get_count (decision vectors)");
    dvs.resize(as_size(values));
    mpi_wire::check(MPI_Recv(dvs.data(), values, MPI_DOUBLE, 0, mpi_wire::kTagDecisionVectors,
                             MPI_COMM_WORLD, MPI_STATUS_IGNORE),
                    "MPI_Recv (decision vectors)");
    std::string error;
    if (command.nx != nx || command.nf != nf ||
        static_cast<long long>(dvs.size()) != command.count * command.nx) {
      error = "rank " + std::to_string(rank) + "'s problem has " + std::to_string(nx) +
              " variables and " + std::to_string(nf) + " fitness values, rank 0's " +
              std::to_string(command.nx) + " and " + std::to_string(command.nf) +
              " (every rank must build the same problem)";
    } else {
      const std::size_t count = as_size(command.count);
      fitnesses.assign(count * as_size(nf), 0.0);
      error = evaluate_share(problem, dvs.data(), count, as_size(nx), as_size(nf),
                             as_size(command.first), rank, fitnesses.data());
      if (error.empty()) {
        evaluated += count;
      }
    }
    if (!error.empty()) {
      mpi_wire::send_error(error);
      continue;
    }
    mpi_wire::check(MPI_Send(fitnesses.data(), as_mpi_count(fitnesses.size(), "values"),
                             MPI_DOUBLE, 0, mpi_wire::kTagFitness, MPI_COMM_WORLD),
                    "MPI_Send (fitness)");
  }
}

}  // namespace stance::design
