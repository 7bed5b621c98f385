#pragma once
// MuJoCo's warnings and errors, caught instead of printed. By default MuJoCo writes warnings
// to stdout and to MUJOCO_LOG.TXT in the working directory, and exits the process on an
// error: neither is acceptable inside a control session. The handlers installed here keep
// the last warning (per thread: tuning runs subjects on a thread pool) for the subject's
// engine fault message, and turn an error into a C++ exception (std::runtime_error with the
// engine's text) that the session reports as a fault of the simulated subject.
#include <string>

namespace stance::sim::mujoco {

// Idempotent and thread-safe.
void install_engine_message_handlers();
// The last warning MuJoCo reported on this thread ("" if none).
std::string last_engine_message();

}  // namespace stance::sim::mujoco
