#include "app/realtime.hpp"

#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace stance::app {

void set_thread_fifo_priority(int priority) {
  sched_param param{};
  param.sched_priority = priority;
  if (const int e = pthread_setschedparam(pthread_self(), SCHED_FIFO, &param); e != 0) {
    throw std::runtime_error("--rt-priority: SCHED_FIFO " + std::to_string(priority) +
                             " refused: " + std::strerror(e) +
                             " (needs root, CAP_SYS_NICE or RLIMIT_RTPRIO >= " +
                             std::to_string(priority) + ")");
  }
}

void enter_realtime(int priority) {
  if (priority < kMinRtPriority || priority > kMaxRtPriority + 1) {
    throw std::runtime_error("--rt-priority " + std::to_string(priority) + ": must be " +
                             std::to_string(kMinRtPriority) + "-" + std::to_string(kMaxRtPriority + 1));
  }
  if (mlockall(MCL_CURRENT | MCL_FUTURE) != 0) {
    const int e = errno;
    throw std::runtime_error(std::string("--rt-priority: mlockall failed: ") + std::strerror(e) +
                             " (needs root, CAP_IPC_LOCK or a large enough RLIMIT_MEMLOCK)");
  }
  try {
    set_thread_fifo_priority(priority);
  } catch (...) {
    munlockall();  // nothing half-applied
    throw;
  }
}

}  // namespace stance::app
