#pragma once
// `--model two-plane|3d` (issue 13, "Selection"): which simulated subject a simulating command
// runs, the same option with the same words on every command of stance and stance-design.
// Header-only because only the executables' command-line code links CLI11. The allowed values
// are sim::parse_subject_model's, so the option and the scenario file's `model` key cannot
// drift apart.
#include <CLI/CLI.hpp>

#include <optional>
#include <string>

#include "sim/subject.hpp"

namespace stance::app {

// What the option's help and every refusal say the values are.
inline constexpr const char* kSubjectModelChoices =
    "two-plane (rung 1, default, fast) or 3d (rung 2: MuJoCo musculoskeletal model)";

// Adds --model to `command`. A value parse_subject_model does not know is a usage error
// (CLI::ValidationError, "--model: 'x' is not a simulated subject model; allowed: ..."), so
// the command refuses it before anything runs. `target` is set only when --model is given.
inline CLI::Option* add_model_option(CLI::App& command, std::optional<sim::SubjectModel>& target,
                                     const std::string& help_suffix = "") {
  const CLI::Validator known_model(
      [](std::string& text) -> std::string {
        if (sim::parse_subject_model(text)) return {};
        return "'" + text + "' is not a simulated subject model; allowed: " + kSubjectModelChoices;
      },
      "", "subject model");
  return command
      .add_option_function<std::string>(
          "--model",
          [&target](const std::string& text) { target = sim::parse_subject_model(text); },
          std::string("Simulated subject: ") + kSubjectModelChoices + help_suffix)
      ->type_name("two-plane|3d")
      ->check(known_model);
}

}  // namespace stance::app
