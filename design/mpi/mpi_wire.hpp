#pragma once
// The messages between rank 0's MpiBfe and the workers' MpiBfe::serve (internal to
// design/mpi/). All on MPI_COMM_WORLD; MPI's non-overtaking rule keeps each pair's messages in
// order, and a process-wide mutex in MpiBfe keeps one batch in flight at a time.
//
//   rank 0 -> worker  kTagCommand  5 x long long  {kind, count, nx, nf, first}
//                     kTagDecisionVectors  count * nx doubles (kind == kBatch, count > 0)
//   worker -> rank 0  kTagFitness  count * nf doubles, in the order received
//                  or kTagError    the error message's characters
//
// Waiting polls (MPI_Iprobe / MPI_Test) with a short sleep instead of OpenMPI's blocking calls,
// which busy-poll: an idle worker would otherwise take the core that rank 0 or a co-located
// worker needs for its evaluations (issue 12 §5's runs use every core for evaluation).
#include <mpi.h>

#include <cstddef>
#include <mutex>
#include <string>

namespace stance::design::mpi_wire {

inline constexpr int kTagCommand = 1201;
inline constexpr int kTagDecisionVectors = 1202;
inline constexpr int kTagFitness = 1203;
inline constexpr int kTagError = 1204;

inline constexpr long long kBatch = 1;
inline constexpr long long kStop = 2;

struct Command {
  long long kind = 0;
  long long count = 0;  // decision vectors in this worker's share
  long long nx = 0;     // rank 0's problem dimension
  long long nf = 0;     // rank 0's fitness dimension
  long long first = 0;  // the share's first decision vector's index in the batch
};

// Held for a whole exchange (a batch, or stop): pagmo may call a bfe from several islands
// threads, and two interleaved batches would mix their replies.
[[nodiscard]] std::mutex& exchange_mutex();

// The contiguous share [begin, end) of a batch of `count` decision vectors that `rank` of
// `size` evaluates: equal blocks, the first count % size ranks one more, rank 0 the first.
struct Share {
  std::size_t begin = 0;
  std::size_t end = 0;
};
[[nodiscard]] Share share_of(std::size_t count, int size, int rank);

// Throws std::runtime_error naming `what` when an MPI call did not return MPI_SUCCESS.
void check(int mpi_result, const char* what);

// Blocks (polling, see above) until a message from `source` with `tag` (MPI_ANY_TAG allowed)
// can be received; returns its status.
[[nodiscard]] MPI_Status wait_for_message(int source, int tag);

// Blocks (polling) until `request` completes.
void wait_for(MPI_Request& request);

void send_command(int worker, const Command& command);
[[nodiscard]] Command receive_command();

// A worker's error reply, and its reception on rank 0 from a probed status.
void send_error(const std::string& message);
[[nodiscard]] std::string receive_error(const MPI_Status& probed);

// A worker that cannot serve (it never reached serve(), or serve() failed) answers every batch
// with `reason` until rank 0 sends stop, so rank 0 reports it instead of waiting.
void refuse_batches_until_stop(const std::string& reason);

}  // namespace stance::design::mpi_wire
