#pragma once
// `stance-design calibrate-baseline`: the baseline-only strength calibration of issue 12 §4
// (design/calibrate/baseline_calibration.hpp) as a command. It writes the calibrated profile
// (config::write_profile) with a [provenance] table saying what was scaled, why, and what
// each posture showed before and after.
#include <CLI/CLI.hpp>

#include "design/command_context.hpp"

namespace stance::design {

void register_calibrate_command(CLI::App& app, CommandContext& context);

}  // namespace stance::design
