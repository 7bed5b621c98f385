#include "design/mpi/mpi_wire.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <climits>
#include <stdexcept>
#include <thread>
#include <vector>

namespace stance::design::mpi_wire {
namespace {

// Polling back-off: a reply usually comes within an evaluation (ms to s); starting at 20 us
// keeps a fast batch's latency small, the 1 ms ceiling keeps an idle rank's CPU use near zero.
class Backoff {
 public:
  void pause() {
    std::this_thread::sleep_for(delay_);
    delay_ = std::min(delay_ * 2, std::chrono::microseconds{1000});
  }

 private:
  std::chrono::microseconds delay_{20};
};

}  // namespace

std::mutex& exchange_mutex() {
  static std::mutex mutex;
  return mutex;
}

Share share_of(std::size_t count, int size, int rank) {
  if (size < 1 || rank < 0 || rank >= size) {
    throw std::invalid_argument("mpi share: rank " + std::to_string(rank) + " of size " +
                                std::to_string(size));
  }
  const auto ranks = static_cast<std::size_t>(size);
  const auto r = static_cast<std::size_t>(rank);
  const std::size_t base = count / ranks;
  const std::size_t extra = count % ranks;
  const std::size_t begin = r * base + std::min(r, extra);
  return Share{begin, begin + base + (r < extra ? 1 : 0)};
}

void check(int mpi_result, const char* what) {
  if (mpi_result == MPI_SUCCESS) {
    return;
  }
  std::array<char, MPI_MAX_ERROR_STRING> text{};
  int length = 0;
  MPI_Error_string(mpi_result, text.data(), &length);
  throw std::runtime_error(std::string("MPI: ") + what + " failed: " +
                           std::string(text.data(), static_cast<std::size_t>(length)));
}

MPI_Status wait_for_message(int source, int tag) {
  Backoff backoff;
  for (;;) {
    int ready = 0;
    MPI_Status status{};
    check(MPI_Iprobe(source, tag, MPI_COMM_WORLD, &ready, &status), "MPI_Iprobe");
    if (ready != 0) {
      return status;
    }
    backoff.pause();
  }
}

void wait_for(MPI_Request& request) {
  Backoff backoff;
  for (;;) {
    int done = 0;
    check(MPI_Test(&request, &done, MPI_STATUS_IGNORE), "MPI_Test");
    if (done != 0) {
      return;
    }
    backoff.pause();
  }
}

void send_command(int worker, const Command& command) {
  const std::array<long long, 5> words{command.kind, command.count, command.nx, command.nf,
                                       command.first};
  check(MPI_Send(words.data(), 5, MPI_LONG_LONG, worker, kTagCommand, MPI_COMM_WORLD),
        "MPI_Send (command)");
}

Command receive_command() {
  (void)wait_for_message(0, kTagCommand);
  std::array<long long, 5> words{};
  check(MPI_Recv(words.data(), 5, MPI_LONG_LONG, 0, kTagCommand, MPI_COMM_WORLD,
                 MPI_STATUS_IGNORE),
        "MPI_Recv (command)");
  return Command{words[0], words[1], words[2], words[3], words[4]};
}

void send_error(const std::string& message) {
  const auto length = static_cast<int>(std::min<std::size_t>(message.size(), INT_MAX));
  check(MPI_Send(message.data(), length, MPI_CHAR, 0, kTagError, MPI_COMM_WORLD),
        "MPI_Send (error)");
}

std::string receive_error(const MPI_Status& probed) {
  int length = 0;
  check(MPI_Get_count(&probed, MPI_CHAR, &length), "MPI_Get_count (error)");
  std::string message(static_cast<std::size_t>(length), '\0');
  check(MPI_Recv(message.data(), length, MPI_CHAR, probed.MPI_SOURCE, kTagError,
                 MPI_COMM_WORLD, MPI_STATUS_IGNORE),
        "MPI_Recv (error)");
  return message;
}

void refuse_batches_until_stop(const std::string& reason) {
  for (;;) {
    const Command command = receive_command();
    if (command.kind == kStop) {
      return;
    }
    // Take the batch's decision vectors off the wire so the next command lines up.
    const MPI_Status probed = wait_for_message(0, kTagDecisionVectors);
    int values = 0;
    check(MPI_Get_count(&probed, MPI_DOUBLE, &values), "MPI_Get_count (decision vectors)");
    std::vector<double> discarded(static_cast<std::size_t>(values));
    check(MPI_Recv(discarded.data(), values, MPI_DOUBLE, 0, kTagDecisionVectors,
                   MPI_COMM_WORLD, MPI_STATUS_IGNORE),
          "MPI_Recv (decision vectors)");
    send_error(reason);
  }
}

}  // namespace stance::design::mpi_wire
