#pragma once
// `stance run`: a standing session against the simulated subject.
#include <cstdint>
#include <optional>
#include <string>

#include "app/control_loop.hpp"
#include "sim/subject.hpp"
#include "telemetry/telemetry_config.hpp"

namespace stance::app {

struct RunOptions {
  std::string subject = "S1";
  std::string limits_file;  // empty: found beside the profile
  std::uint64_t seed = 1;
  std::optional<double> duration_s;  // default: the built-in session's length
  StimulationMode stimulation = StimulationMode::feedback;
  double gain_scale = 1.0;  // multiplies every PID gain, as stance trial --gain-scale
  bool walker = true;
  // --model: which simulated subject runs (default two-plane); not given: none was asked for,
  // which is what a --drivers can session needs (its subject is not simulated here).
  std::optional<sim::SubjectModel> model;
  // --arm-support: which arms hold the walker (rung 2 can hold it with one).
  config::ArmSupport arm_support = config::ArmSupport::two_arm;
  bool paced = false;
  int rt_priority = 0;  // > 0: SCHED_FIFO at this priority with memory locked (app/realtime.hpp)
  bool interactive = false;
  std::string commands_file;  // timed script instead of the built-in session
  std::string record_file;  // with its sidecar record_file + ".json" (app/recording_file.hpp)
  std::string command_line;  // argv joined with spaces: what the sidecar says ran
  std::string summary_json_file;
  bool quiet = false;  // no per-second status lines
  // "sim": the simulated subject in-process; "can": CAN devices (hardware, or stance-devsim)
  // on the SocketCAN interface can_if, paced in real time by the bus clock.
  std::string drivers = "sim";
  std::string can_if = "vcan0";
  // Bus seconds per wall second for --drivers can on a virtual interface (an emulated test
  // rig whose devices run at the same scale); 1 on hardware. See SocketCanOptions.
  double can_time_scale = 1.0;
  // Telemetry over DDS (issue 5): published by default; --no-telemetry, --domain,
  // --telemetry-config, --security, --allow-remote-commands.
  telemetry::TelemetryOverrides telemetry;
};

// Returns the process exit code; prints errors to stderr.
int run_session(const RunOptions& options);

}  // namespace stance::app
