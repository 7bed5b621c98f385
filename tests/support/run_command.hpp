#pragma once
// Running a command as a user would, for the tests of the executables (stance, stance-design,
// stance-devsim): through /bin/sh, stdout and stderr captured together, and its exit status.
#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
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

// The same with stdout and stderr written to the file `log` (kept for a look after a failure,
// and a file rather than a pipe for programs that run a while), then read back into output.
inline CommandResult run_command_logged(const std::string& command, const std::filesystem::path& log) {
  CommandResult r;
  const int status = std::system((command + " > '" + log.string() + "' 2>&1").c_str());
  r.exit_code = status != -1 && WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream in(log);
  std::ostringstream text;
  text << in.rdbuf();
  r.output = text.str();
  return r;
}

}  // namespace stance::test
