// stance-design: the offline design tools of issue 12 (identify the subject's model, tune the
// controller in simulation). Separate from the bedside `stance`; only this executable links
// pagmo, the least-squares solver and MPI. Each subcommand registers itself.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <exception>

#include "design/calibrate/calibrate_command.hpp"
#include "design/command_context.hpp"
#include "design/delay_margin/delay_margin_command.hpp"
#include "design/identify/identify_command.hpp"
#include "design/tune_command.hpp"
#ifdef STANCE_DESIGN_MPI
#include "design/mpi/mpi_bfe.hpp"
#include "design/mpi/mpi_session.hpp"
#endif

int main(int argc, char** argv) {
  using namespace stance;
#ifdef STANCE_DESIGN_MPI
  // Before any thread starts (MpiSession's contract); a no-op without mpirun.
  design::MpiSession mpi(argc, argv);
  design::set_mpi_hooks({[&mpi] { return mpi.size(); }, [&mpi] { return !mpi.is_root(); },
                         [] { return pagmo::bfe(design::MpiBfe{}); },
                         [](const pagmo::problem& p) { design::MpiBfe::serve(p); }});
#endif
  CLI::App cli{"stance-design: identify a subject's model and tune its controller in simulation"};
  cli.require_subcommand(1);
  design::CommandContext context;
  for (int i = 0; i < argc; ++i) {
    if (i > 0) context.command_line += ' ';
    context.command_line += argv[i];
  }
  design::identify::register_identify_command(cli);
  design::register_tune_command(cli, context);
  design::register_calibrate_command(cli, context);
  design::register_delay_margin_command(cli, context);
  try {
    cli.parse(argc, argv);
  } catch (const CLI::RuntimeError& e) {
    return e.get_exit_code();  // a subcommand that ended with its own code (identify)
  } catch (const CLI::ParseError& e) {
    const int code = cli.exit(e);
    return code == 0 ? 0 : 2;  // bad options are bad input
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
  return context.exit_code;
}
