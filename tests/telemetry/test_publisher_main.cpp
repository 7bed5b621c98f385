// telemetry_test_publisher: the control loop against the simulated subject, paced in real
// time at --rate-hz, offering every tick to a TelemetryPublisher exactly as `stance run` does,
// for the DDS integration tests (a publisher process the monitors run against). The default
// script stands the subject up and then sends a command every 250 ms that the supervisor
// refuses ("stand" while standing), so the events topic carries a steady stream the tests can
// count losses on.
//   READY                  once the publisher exists (and --wait-readers monitors matched)
//   PUBLISHER {json}       at the end: the publisher's counters
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <deque>
#include <thread>

#include "app/command_script.hpp"
#include "app/sim_session.hpp"
#include "config/load.hpp"
#include "telemetry/launch.hpp"

namespace {

std::atomic<bool> g_stop{false};
void on_signal(int) { g_stop = true; }

std::string default_script(double duration_s) {
  std::string s = "0.2 stand\n";
  for (double t = 4.0; t < duration_s; t += 0.25) s += std::to_string(t) + " stand\n";
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace stance;
  CLI::App cli{"telemetry_test_publisher: a paced simulated session publishing telemetry"};
  double rate_hz = 100.0;
  double duration_s = 10.0;
  std::string commands_file;
  std::string config_file;
  std::string security_dir;
  bool allow_remote = false;
  int wait_readers = 0;
  cli.add_option("--rate-hz", rate_hz, "Control rate (the profile's [control] rate_hz)")
      ->check(CLI::Range(1.0, 5000.0));
  cli.add_option("--duration", duration_s, "Seconds to run")->check(CLI::PositiveNumber);
  cli.add_option("--commands", commands_file, "Timed command script instead of the default");
  cli.add_option("--telemetry-config", config_file, "TOML file with a [telemetry] table");
  cli.add_option("--security", security_dir, "Identity directory for DDS Security");
  cli.add_flag("--allow-remote-commands", allow_remote, "Accept commands on rt/stance/command");
  cli.add_option("--wait-readers", wait_readers,
                 "Wait for this many telemetry readers (and 1 s for discovery to settle) first");
  CLI11_PARSE(cli, argc, argv);

  try {
    config::Profile profile = config::load_profile_by_name("S1");
    profile.control.rate_hz = rate_hz;
    telemetry::TelemetryOverrides overrides;
    overrides.config_file = config_file;
    overrides.security_dir = security_dir;
    overrides.allow_remote_commands = allow_remote;
    const telemetry::TelemetryConfig tc =
        telemetry::resolve_telemetry_config(overrides, profile.control.rate_hz);

    std::vector<app::TimedCommand> script =
        commands_file.empty() ? app::parse_command_script(default_script(duration_s), "default")
                              : app::load_command_script(commands_file);
    std::deque<app::TimedCommand> pending(script.begin(), script.end());

    app::SimSession session(profile, sim::SimOptions{}, app::LoopOptions{});
    const std::unique_ptr<telemetry::TelemetryPublisher> started =
        telemetry::start_telemetry(tc, profile);
    if (!started) throw std::runtime_error("telemetry is disabled in the config");
    telemetry::TelemetryPublisher& publisher = *started;
    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);
    while (publisher.telemetry_readers() < wait_readers && !g_stop) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    // Discovery is asymmetric: our writer can match a reader a moment before that reader has
    // matched our writer, and samples in between are discarded by the reader. A monitor
    // counts losses from its first sample, so let both sides finish before the first tick.
    if (wait_readers > 0) std::this_thread::sleep_for(std::chrono::seconds(1));
    std::printf("READY\n");
    std::fflush(stdout);

    const auto wall_start = std::chrono::steady_clock::now();
    for (Nanos t = session.next_time(); t <= from_seconds(duration_s) && !g_stop;
         t = session.next_time()) {
      std::optional<states::Command> cmd;
      if (!pending.empty() && pending.front().t <= t) {
        cmd = pending.front().command;
        pending.pop_front();
      } else {
        cmd = publisher.poll_command();
      }
      std::this_thread::sleep_until(wall_start + std::chrono::nanoseconds(t));
      const app::TickRecord& rec = session.step(cmd);
      publisher.offer(rec, session.loop().decision(), session.loop().events());
      for (const states::Event& e : session.loop().events()) {
        std::fprintf(stderr, "event %s %s -> %s %s [%s]\n", std::string(to_string(e.kind)).c_str(),
                     std::string(to_string(e.from)).c_str(), std::string(to_string(e.to)).c_str(),
                     e.why.text.c_str(), e.command.c_str());
      }
    }
    const telemetry::PublisherStats s = publisher.shutdown();
    nlohmann::json j{{"offered", s.offered},
                     {"dropped", s.dropped},
                     {"published", s.published},
                     {"write_failures", s.write_failures},
                     {"states_published", s.states_published},
                     {"events_published", s.events_published},
                     {"events_dropped", s.events_dropped},
                     {"display_published", s.display_published},
                     {"frames_published", s.frames_published},
                     {"final_state", std::string(to_string(session.loop().decision().state))}};
    std::printf("PUBLISHER %s\n", j.dump().c_str());
    std::fflush(stdout);
    return 0;
  } catch (const config::ConfigError& e) {
    std::fprintf(stderr, "configuration rejected; nothing was started:\n%s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
}
