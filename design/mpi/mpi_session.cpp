#include "design/mpi/mpi_session.hpp"

#include <mpi.h>

#include <cstdio>
#include <cstdlib>
#include <stdexcept>

#include "design/mpi/mpi_wire.hpp"

namespace stance::design {
namespace {

MpiSession* the_session = nullptr;

bool set(const char* value) { return value != nullptr && value[0] != '\0'; }

}  // namespace

bool launched_by_mpirun(const std::function<const char*(const char*)>& getenv) {
  return set(getenv("OMPI_COMM_WORLD_SIZE")) || set(getenv("PMIX_RANK"));
}

MpiSession::MpiSession(int& argc, char**& argv) {
  if (the_session != nullptr) {
    throw std::runtime_error("MPI: a process has one MpiSession; a second was made");
  }
  if (launched_by_mpirun([](const char* name) { return std::getenv(name); })) {
    // overwrite = 0: a value the user set wins.
    ::setenv("OMPI_MCA_btl_vader_single_copy_mechanism", "none", 0);
    int provided = MPI_THREAD_SINGLE;
    mpi_wire::check(MPI_Init_thread(&argc, &argv, MPI_THREAD_SERIALIZED, &provided),
                    "MPI_Init_thread");
    active_ = true;
    if (provided < MPI_THREAD_SERIALIZED) {
      MPI_Finalize();
      throw std::runtime_error(
          "MPI: the MPI library gives thread level " + std::to_string(provided) +
          ", stance-design needs MPI_THREAD_SERIALIZED (" +
          std::to_string(MPI_THREAD_SERIALIZED) + ")");
    }
    mpi_wire::check(MPI_Comm_rank(MPI_COMM_WORLD, &rank_), "MPI_Comm_rank");
    mpi_wire::check(MPI_Comm_size(MPI_COMM_WORLD, &size_), "MPI_Comm_size");
  }
  the_session = this;
}

MpiSession::~MpiSession() {
  the_session = nullptr;
  if (!active_) {
    return;
  }
  try {
    if (is_root()) {
      stop_workers();
    } else if (!released_) {
      mpi_wire::refuse_batches_until_stop(
          "rank " + std::to_string(rank_) +
          " is not serving batches: it ended before MpiBfe::serve or serve failed (see that "
          "rank's error output)");
    }
  } catch (const std::exception& error) {
    // MPI itself failed: finalising could wait for a peer forever, so end the whole job.
    std::fprintf(stderr, "stance-design: rank %d: %s; aborting the MPI job\n", rank_,
                 error.what());
    MPI_Abort(MPI_COMM_WORLD, 1);
  }
  MPI_Finalize();
}

void MpiSession::stop_workers() {
  if (!is_root()) {
    throw std::logic_error("MpiSession::stop_workers is rank 0's; called on rank " +
                           std::to_string(rank_));
  }
  const std::lock_guard<std::mutex> exchange(mpi_wire::exchange_mutex());
  if (workers_stopped_) {
    return;
  }
  workers_stopped_ = true;
  for (int worker = 1; worker < size_; ++worker) {
    mpi_wire::send_command(worker, mpi_wire::Command{mpi_wire::kStop, 0, 0, 0, 0});
  }
}

MpiSession* MpiSession::current() { return the_session; }

}  // namespace stance::design
