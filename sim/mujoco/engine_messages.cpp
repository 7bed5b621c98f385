#include "sim/mujoco/engine_messages.hpp"

#include <mujoco/mujoco.h>

#include <mutex>
#include <stdexcept>

namespace stance::sim::mujoco {

namespace {

thread_local std::string t_last_warning;

void on_warning(const char* message) { t_last_warning = message != nullptr ? message : ""; }

// MuJoCo is C; on x86-64 Linux its frames carry unwind tables (GCC's default
// -fasynchronous-unwind-tables), so an exception can pass through them.
[[noreturn]] void on_error(const char* message) {
  throw std::runtime_error(std::string("MuJoCo error: ") + (message != nullptr ? message : ""));
}

}  // namespace

void install_engine_message_handlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    mju_user_warning = on_warning;
    mju_user_error = on_error;
  });
}

std::string last_engine_message() { return t_last_warning; }

}  // namespace stance::sim::mujoco
