// Minimal for the identify branch's own build; replaced by wip-tune's at merge.
#include <CLI/CLI.hpp>

#include "design/identify/identify_command.hpp"

int main(int argc, char** argv) {
  CLI::App app{"stance-design: offline design tools for stance"};
  app.require_subcommand(1);
  stance::design::identify::register_identify_command(app);
  CLI11_PARSE(app, argc, argv);
  return 0;
}
