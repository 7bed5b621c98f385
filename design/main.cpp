// stance-design: the offline design tools of issue 12 (identify the subject's model, tune the
// controller in simulation). Separate from the bedside `stance`; only this executable links
// pagmo, the least-squares solver and MPI. Each subcommand registers itself.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <exception>

#include "design/command_context.hpp"
#include "design/tune_command.hpp"

int main(int argc, char** argv) {
  using namespace stance;
  CLI::App cli{"stance-design: identify a subject's model and tune its controller in simulation"};
  cli.require_subcommand(1);
  design::CommandContext context;
  for (int i = 0; i < argc; ++i) {
    if (i > 0) context.command_line += ' ';
    context.command_line += argv[i];
  }
  design::register_tune_command(cli, context);
  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = cli.exit(e);
    return code == 0 ? 0 : 2;  // bad options are bad input
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
  return context.exit_code;
}
