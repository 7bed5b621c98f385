#pragma once
// What every stance-design subcommand shares: the command line as typed (for [provenance])
// and where it puts its exit code (CLI11 callbacks return nothing).
#include <string>

namespace stance::design {

struct CommandContext {
  std::string command_line;
  int exit_code = 0;
};

}  // namespace stance::design
