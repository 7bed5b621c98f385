// stance: the bedside controller of a standing neuroprosthesis. This executable is the
// composition root: it parses the command line and hands over to one command.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <exception>
#include <map>
#include <string>

#include "app/check_config_command.hpp"
#include "app/model_option.hpp"
#include "app/run_command.hpp"
#include "app/scenario_command.hpp"
#include "app/trial_command.hpp"
#include "config/load.hpp"

int main(int argc, char** argv) {
  using namespace stance;
  CLI::App cli{"stance: standing neuroprosthesis controller (simulated subject by default)"};
  cli.require_subcommand(1);

  app::RunOptions run;
  std::string stimulation = "feedback";
  bool no_walker = false;
  CLI::App* run_cmd = cli.add_subcommand(
      "run", "Run a standing session: seated -> stand -> quiet standing -> 12 pulls -> sit");
  run_cmd->add_option("--subject", run.subject, "Profile name (config/subjects/) or path")
      ->capture_default_str();
  run_cmd->add_option("--limits", run.limits_file,
                      "Site limits file (default: limits.toml beside the profile's config dir)");
  run_cmd->add_option("--seed", run.seed, "Seed of the simulated subject and the pull order")
      ->capture_default_str();
  run_cmd->add_option("--duration", run.duration_s,
                      "Simulated seconds to run (default: the whole session)")
      ->check(CLI::PositiveNumber);
  run_cmd->add_option("--stimulation", stimulation,
                      "none: no stimulation; baseline: open-loop baseline; feedback: CoP feedback")
      ->check(CLI::IsMember({"none", "baseline", "feedback"}))
      ->capture_default_str();
  run_cmd->add_option("--gain-scale", run.gain_scale, "Multiply every PID gain by K")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  run_cmd->add_flag("--no-walker", no_walker, "The simulated subject has no walker to hold");
  app::add_model_option(*run_cmd, run.model, " (--drivers sim only)");
  run_cmd
      ->add_option_function<std::string>(
          "--arm-support",
          [&run](const std::string& text) {
            run.arm_support = text == "right-arm"  ? config::ArmSupport::right_arm
                              : text == "left-arm" ? config::ArmSupport::left_arm
                                                   : config::ArmSupport::two_arm;
          },
          "Which arms hold the walker: two-arm (default), right-arm or left-arm (one arm: the "
          "3-D subject only, seed 000 §II.I)")
      ->check(CLI::IsMember({"two-arm", "right-arm", "left-arm"}));
  run_cmd->add_flag("--paced", run.paced, "Pace the loop in real time (default: lock-step)");
  run_cmd->add_option("--rt-priority", run.rt_priority,
                      "Real-time runs (--paced, --interactive, --drivers can): the control loop "
                      "runs SCHED_FIFO at this priority with memory locked (mlockall), and a tick "
                      "whose work overruns its period faults (loop_overrun); a simulated session's watchdog thread "
                      "runs one above. Needs root or CAP_SYS_NICE. Tick lateness is measured and "
                      "reported either way")
      ->check(CLI::Range(1, 97));
  run_cmd->add_option("--commands", run.commands_file,
                      "Timed command script ('<t_s> <command>' per line) instead of the built-in "
                      "session");
  run_cmd->add_option("--record", run.record_file, "Write one CSV row per control tick");
  run_cmd->add_option("--summary-json", run.summary_json_file, "Write the session summary");
  run_cmd->add_flag("--interactive", run.interactive,
                    "Read operator commands from the terminal while the session runs in real "
                    "time; SPACE or ESC is estop at once; 'quit' when seated");
  run_cmd->add_flag("--quiet", run.quiet, "No per-second status lines");
  run_cmd->add_option("--drivers", run.drivers,
                      "sim: the simulated subject in-process; can: CAN devices (hardware or "
                      "stance-devsim) on --can-if, paced in real time")
      ->check(CLI::IsMember({"sim", "can"}))
      ->capture_default_str();
  run_cmd->add_option("--can-if", run.can_if, "SocketCAN interface for --drivers can")
      ->capture_default_str();
  run_cmd->add_option("--can-time-scale", run.can_time_scale,
                      "--drivers can on a virtual interface only: the bus clock runs at this "
                      "fraction of the wall clock, for an emulated rig too slow for real time "
                      "(stance-devsim --time-scale must match)")
      ->check(CLI::Range(0.01, 1.0))
      ->capture_default_str();
  // Telemetry over DDS (telemetry/, issue 5).
  run_cmd->add_flag("--no-telemetry", run.telemetry.disable, "Do not publish telemetry over DDS");
  run_cmd->add_option("--domain", run.telemetry.domain_id,
                      "DDS domain id (default: the telemetry config's, 0)")
      ->check(CLI::Range(0, 232));
  run_cmd->add_option("--telemetry-config", run.telemetry.config_file,
                      "TOML file with a [telemetry] table (default: config/telemetry.toml)");
  run_cmd->add_option("--security", run.telemetry.security_dir,
                      "DDS Security identity directory (scripts/security/make-lab-pki)");
  run_cmd->add_flag("--allow-remote-commands", run.telemetry.allow_remote_commands,
                    "Accept operator commands on rt/stance/command (requires --security)");

  app::TrialCommandOptions trial;
  std::string postures_csv;
  CLI::App* trial_cmd = cli.add_subcommand(
      "trial", "Run seed 001's perturbation protocol (baseline vs feedback) and print Table 4");
  trial_cmd->add_option("--subject", trial.subject, "Profile name or path")->capture_default_str();
  trial_cmd->add_option("--limits", trial.limits_file, "Site limits file");
  trial_cmd->add_option("--seed", trial.seed, "Seed of the pull order and the subjects")
      ->capture_default_str();
  trial_cmd->add_option("--gain-scale", trial.gain_scale, "Multiply every PID gain by K")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  std::optional<sim::SubjectModel> trial_model;
  app::add_model_option(*trial_cmd, trial_model);
  trial_cmd->add_option("--postures", postures_csv,
                        "Comma-separated subset of erect,forward,forward-right,forward-left");
  trial_cmd->add_option("--trials", trial.trials, "Trials per posture and condition (12 pulls each)")
      ->check(CLI::Range(1, 100))
      ->capture_default_str();
  trial_cmd->add_option("--csv", trial.csv_file, "Write one row per cycle");
  trial_cmd->add_option("--json", trial.json_file, "Write cycles, comparisons and trials as JSON");
  trial_cmd->add_flag("--quiet", trial.quiet, "No per-trial progress lines");

  std::string check_file;
  std::string check_limits;
  std::optional<sim::SubjectModel> check_model;
  CLI::App* check_cmd = cli.add_subcommand(
      "check-config",
      "Validate a subject profile and print what it loaded; with --model, also that the "
      "simulated subject builds from it");
  check_cmd->add_option("file", check_file, "Profile name or path")->required();
  check_cmd->add_option("--limits", check_limits, "Site limits file");
  app::add_model_option(*check_cmd, check_model,
                        ". Also applies that subject's own checks at load, exit 2 naming the "
                        "key: 3d refuses subject.height_m outside 1.4-2.1 m and subject.mass_kg "
                        "giving a body mass index outside 15-40 (its segment scaling's range). "
                        "Without it, only the loader's checks");

  app::ScenarioCommandOptions scenario;
  std::string scenario_record;
  CLI::App* scenario_cmd = cli.add_subcommand(
      "scenario", "Run fault-injection scenario files (docs/scenarios.md) against the simulated "
                  "subject; PASS/FAIL per expectation, non-zero exit on any failure");
  scenario_cmd->add_option("files", scenario.files, "Scenario TOML files")->required();
  app::add_model_option(*scenario_cmd, scenario.model,
                        "; given, it overrides every file's [scenario] model");
  scenario_cmd->add_flag("--quiet", scenario.quiet, "Only the PASS/FAIL lines, not the events");
  scenario_cmd->add_option("--record", scenario_record,
                           "Write one CSV row per control tick (one scenario file only)");

  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return cli.exit(e);
  }

  try {
    std::string command_line;  // for the recordings' sidecars
    for (int i = 0; i < argc; ++i) {
      if (i > 0) command_line.push_back(' ');
      command_line += argv[i];
    }
    if (*run_cmd) {
      run.stimulation = *app::parse_stimulation_mode(stimulation);
      run.walker = !no_walker;
      run.command_line = command_line;
      return app::run_session(run);
    }
    if (*trial_cmd) {
      if (!postures_csv.empty()) {
        trial.postures.clear();
        std::string item;
        for (char c : postures_csv + ",") {
          if (c == ',') {
            if (!item.empty()) trial.postures.push_back(item);
            item.clear();
          } else if (c != ' ') {
            item.push_back(c);
          }
        }
      }
      trial.model = trial_model.value_or(sim::SubjectModel::two_plane);
      return app::run_trial_command(trial);
    }
    if (*check_cmd) return app::check_config(check_file, check_limits, check_model);
    if (*scenario_cmd) {
      if (!scenario_record.empty()) scenario.record_file = scenario_record;
      scenario.command_line = command_line;
      return app::run_scenario_command(scenario);
    }
  } catch (const config::ConfigError& e) {
    std::fprintf(stderr, "configuration rejected; nothing was started:\n%s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
  return 0;
}
