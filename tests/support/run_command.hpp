#pragma once
// Running a command as a user would, for the tests of the executables (stance, stance-design,
// stance-devsim): through /bin/sh, stdout and stderr captured together, and its exit status.
#include <sys/wait.h>

#include <cstdio>
#include <string>

namespace stance::test {

struct CommandResult {
  // The command's exit status; -1 when it could not be started or did not exit by itself
  // (killed by a signal: a crash, an abort).
  int exit_code = -1;
  std::string output;  // stdout and stderr together, in the order written
};

// Runs `command` (a shell command line) with its stderr joined to its stdout.
inline CommandResult run_command(const std::string& command) {
  CommandResult r;
  FILE* p = popen((command + " 2>&1").c_str(), "r");
  if (p == nullptr) return r;
  char buf[4096];
  std::size_t n = 0;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) r.output.append(buf, n);
  const int status = pclose(p);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

}  // namespace stance::test
