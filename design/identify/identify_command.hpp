#pragma once
// `stance-design identify --subject S --record SESSION.csv --out FITTED.toml [--fit ue,strength]
// [--seed N]` (issue 12 §2): fits the simulated subject's arms and strengths to one recording
// and writes the fitted profile with its provenance. Exit codes: 0 written; 2 refused (a
// recording of another subject, or of the 3-D subject, since the replay runs rung 1; missing
// columns, pulls, quiet standing or sidecar; a bad option) with the reason on stderr and
// nothing written.
#include <cstdint>
#include <optional>
#include <string>

namespace CLI {
class App;
}

namespace stance::design::identify {

struct IdentifyCommandOptions {
  std::string subject;
  std::string record;
  std::string out;
  std::string fit = "ue,strength";
  std::optional<std::uint64_t> seed;  // postural noise in the replay; none: off
};

// Runs one identification; returns the exit code.
int run_identify_command(const IdentifyCommandOptions& options);

// Adds the `identify` subcommand; its callback throws CLI::RuntimeError(code) when the
// command does not exit 0 (after printing why), so CLI11_PARSE / app.exit() return the code.
void register_identify_command(CLI::App& app);

}  // namespace stance::design::identify
