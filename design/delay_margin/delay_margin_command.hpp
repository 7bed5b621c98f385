#pragma once
// `stance-design delay-margin [--kp 750 --kd 350] [--butterworth [--rate-hz 100]]
// [--mass 76 --inertia 66 --com-height 0.87] --json OUT` (issue 14, "Evaluations that
// reproduce the seeds"): the delay margins of seed 002's PD-controlled pendulum
// (delay_margin.hpp), printed as a table and written as JSON (atomically). Exit codes: 0
// written; 2 refused (a non-positive mass, inertia, height or rate, a negative gain, a loop
// with no gain crossover or unstable at zero delay, a missing --json directory), with the
// reason on stderr naming the option, and nothing written.
#include <CLI/CLI.hpp>

#include "design/command_context.hpp"

namespace stance::design {

void register_delay_margin_command(CLI::App& app, CommandContext& context);

}  // namespace stance::design
