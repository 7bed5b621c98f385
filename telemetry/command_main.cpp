// stance-command: sends one operator command to a stance whose remote commanding is enabled
// (issue 5, "Security"). That stance only listens with DDS Security on, so this tool needs an
// identity whose permissions allow publishing rt/stance/command (scripts/security/
// make-lab-pki's "commander"). Prints one line "RESULT <result>" and exits with:
//   0 acknowledged by the controller, 3 not permitted (access control refused the writer),
//   4 no controller matched (not running, commanding off, or not authenticated),
//   5 write failed or not acknowledged, 2 bad arguments or configuration.
#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>
#include <optional>

#include "config/load.hpp"
#include "states/types.hpp"
#include "telemetry/participant.hpp"
#include "telemetry/remote_commands.hpp"
#include "telemetry/telemetry_config.hpp"

int main(int argc, char** argv) {
  using namespace stance;
  using namespace stance::telemetry;
  CLI::App cli{"stance-command: send one command to stance over DDS (DDS Security required)"};
  std::string text;
  std::string config_file;
  std::optional<int> domain;
  std::string transport;
  std::string interface;
  std::string security_dir;
  std::string sender = "stance-command";
  double timeout_s = 10.0;
  cli.add_option("command", text, "e.g. \"stand\", \"lean forward-right\", \"estop\"")->required();
  cli.add_option("--telemetry-config", config_file, "TOML file with a [telemetry] table");
  cli.add_option("--domain", domain, "DDS domain id (default 0)")->check(CLI::Range(0, kMaxDomainId));
  cli.add_option("--transport", transport, "builtin | shm | udp | loopback")
      ->check(CLI::IsMember({"builtin", "shm", "udp", "loopback"}));
  cli.add_option("--interface", interface, "Network interface for --transport udp");
  cli.add_option("--security", security_dir, "Identity directory (scripts/security/make-lab-pki)");
  cli.add_option("--sender", sender, "Name the controller logs the command under")
      ->capture_default_str();
  cli.add_option("--timeout", timeout_s, "Seconds to wait for the controller to match and ack")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  CLI11_PARSE(cli, argc, argv);

  const states::ParsedCommand parsed = states::parse_command(text);
  if (!parsed.command) {
    std::fprintf(stderr, "not a command: '%s': %s\n", text.c_str(), parsed.error.c_str());
    return 2;
  }
  try {
    TelemetryConfig config =
        config_file.empty() ? TelemetryConfig{} : load_telemetry_config(config_file);
    ParticipantConfig& pc = config.participant;
    pc.name = "stance-command";
    if (domain) pc.domain_id = *domain;
    if (!transport.empty()) pc.transport = *parse_transport(transport);
    if (!interface.empty()) pc.interface = interface;
    if (!security_dir.empty()) pc.security.directory = security_dir;
    validate_participant(pc, config_file.empty() ? "(command line)" : config_file);
    if (!pc.security.enabled()) {
      std::fprintf(stderr,
                   "warning: no --security identity: a stance with remote commanding enabled "
                   "requires DDS Security and will not match this participant\n");
    }
    Participant participant(pc);
    const SendResult r = send_command(
        participant, sender, states::to_string(*parsed.command),
        std::chrono::milliseconds(static_cast<long long>(timeout_s * 1000.0)));
    std::printf("RESULT %s\n", to_string(r).c_str());
    switch (r) {
      case SendResult::acknowledged: return 0;
      case SendResult::not_permitted:
        std::fprintf(stderr, "not permitted: access control does not allow this identity to "
                             "publish rt/stance/command\n");
        return 3;
      case SendResult::no_controller:
        std::fprintf(stderr, "no stance accepting remote commands matched within %.1f s\n",
                     timeout_s);
        return 4;
      case SendResult::write_failed:
      case SendResult::not_acknowledged: return 5;
    }
    return 5;
  } catch (const config::ConfigError& e) {
    std::fprintf(stderr, "configuration rejected:\n%s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  }
}
