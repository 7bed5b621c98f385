#pragma once
// The process's part in an MPI run of `stance-design` (issue 12 §3: "mpirun -np N
// stance-design tune ... gives, for the same seed, the same result as one process").
//
// One MpiSession lives in main(), constructed before any thread starts. Under mpirun it
// initialises MPI (MPI_Init_thread, MPI_THREAD_SERIALIZED: pagmo may call a batch evaluator
// from an island's thread, never from two threads at once — MpiBfe serialises its batches);
// without a launcher it leaves MPI alone entirely (size 1, rank 0), so a plain
// `stance-design tune` neither needs nor starts an MPI runtime.
//
// Rank 0 runs the optimiser and evaluates batches through MpiBfe; every other rank builds the
// same problem and calls MpiBfe::serve(problem) until rank 0 releases it. The destructor ends
// the run in an order that cannot leave a rank waiting:
// - rank 0 releases the workers (stop_workers(), if not called already), then finalises;
// - a worker that never reached serve(), or whose serve() ended with an exception, answers
//   every batch rank 0 still sends with an error naming its rank (so rank 0 reports it and
//   stops instead of waiting for fitnesses that will never come) until released, then
//   finalises.
//
// Containers: OpenMPI's shared-memory transport tries cross-memory attach (process_vm_readv),
// which container sandboxes usually forbid; the session sets
// OMPI_MCA_btl_vader_single_copy_mechanism=none before MPI_Init unless the environment already
// sets it (batches here are kilobytes, so the copy it saves does not matter).
#include <functional>
#include <string>

namespace stance::design {

// Whether this process was started by an MPI launcher: OpenMPI's mpirun/mpiexec set
// OMPI_COMM_WORLD_SIZE in each process, PMIx launchers (srun --mpi=pmix, prterun) PMIX_RANK.
// `getenv` is the environment lookup (std::getenv in production, a map in tests).
[[nodiscard]] bool launched_by_mpirun(const std::function<const char*(const char*)>& getenv);

class MpiSession {
 public:
  // Initialises MPI when launched_by_mpirun(std::getenv), else nothing. Throws
  // std::runtime_error if a second session is made, if MPI_Init_thread fails, or if the MPI
  // library cannot give MPI_THREAD_SERIALIZED.
  MpiSession(int& argc, char**& argv);
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;

  // True when this process initialised MPI (under a launcher, even with -np 1).
  [[nodiscard]] bool active() const { return active_; }
  [[nodiscard]] int rank() const { return rank_; }
  [[nodiscard]] int size() const { return size_; }
  [[nodiscard]] bool is_root() const { return rank_ == 0; }

  // Rank 0 only (std::logic_error elsewhere): tells every worker to return from serve().
  // Idempotent. MpiBfe cannot distribute batches afterwards.
  void stop_workers();
  [[nodiscard]] bool workers_stopped() const { return workers_stopped_; }

  // The session of this process, or nullptr when none exists.
  [[nodiscard]] static MpiSession* current();

 private:
  friend class MpiBfe;
  // Set by MpiBfe::serve on a worker when rank 0 released it.
  void mark_released() { released_ = true; }
  [[nodiscard]] bool released() const { return released_; }

  bool active_ = false;
  int rank_ = 0;
  int size_ = 1;
  bool workers_stopped_ = false;
  bool released_ = false;
};

}  // namespace stance::design
