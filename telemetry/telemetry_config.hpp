#pragma once
// How stance talks DDS: domain, transport, rates, history depths, remote commanding and DDS
// Security. Read from the [telemetry] table of a TOML file (config/telemetry.toml by default),
// then overridden by `stance run`'s command line. Bad values are rejected with file, key,
// value and rule as config::ConfigError, before anything is started.
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>

namespace stance::telemetry {

// Which Fast DDS transports a participant uses.
enum class Transport {
  builtin,   // Fast DDS's defaults: UDPv4 on every interface + shared memory (standard tools find it)
  shm,       // shared memory only: same machine, no network traffic at all
  udp,       // UDPv4 on one named network interface (e.g. the lab network's "eth1")
  loopback,  // UDPv4 pinned to 127.0.0.1, with 127.0.0.1 as the only initial peer
};
std::string to_string(Transport t);
std::optional<Transport> parse_transport(const std::string& s);

// DDS Security (PKI-DH authentication, signed governance and permissions, AES-GCM): one
// identity directory as scripts/security/make-lab-pki writes it. Empty: no security.
struct SecurityConfig {
  std::filesystem::path directory;
  bool enabled() const { return !directory.empty(); }
};

struct ParticipantConfig {
  int domain_id = 0;  // the DDS default, so standard tools find stance
  Transport transport = Transport::builtin;
  std::string interface;  // Transport::udp only
  SecurityConfig security;
  std::string name = "stance";  // participant name, shown by discovery tools
};

struct TelemetryConfig {
  bool enabled = true;  // `stance run` publishes by default
  ParticipantConfig participant;
  int decimation = 1;                 // publish every Nth control tick on rt/stance/telemetry
  std::size_t queue_capacity = 1024;  // telemetry samples buffered between loop and publisher
  int event_history = 100;            // events a late monitor receives (keep last N)
  double display_rate_hz = 30.0;      // rt/stance/display
  double jpeg_rate_hz = 2.0;          // rt/stance/display_jpeg; 0: off
  int jpeg_quality = 80;
  int jpeg_size_px = 480;             // square frames
  bool allow_remote_commands = false;  // rt/stance/command; requires security
  std::string source_file;             // where it was read from, "" for defaults
};

// What an executable's command line may change (stance run; see telemetry/launch.hpp).
struct TelemetryOverrides {
  bool disable = false;                // --no-telemetry
  std::optional<int> domain_id;        // --domain N
  std::string config_file;             // --telemetry-config FILE (default config/telemetry.toml)
  std::string security_dir;            // --security DIR
  bool allow_remote_commands = false;  // --allow-remote-commands
};

// The least rate rt/stance/telemetry may have (issue 5: "at 50 Hz or more").
constexpr double kMinTelemetryRateHz = 50.0;
constexpr int kMaxDomainId = 232;  // RTPS port mapping limit of the default port parameters

// Reads the [telemetry] table of `file`. Relative paths in it (security.directory) are taken
// relative to the file's directory. Throws config::ConfigError naming every bad value.
TelemetryConfig load_telemetry_config(const std::filesystem::path& file);

// config/telemetry.toml of the configuration directory, if it exists; else the defaults.
TelemetryConfig load_default_telemetry_config();

// Rules across fields and against the loop rate, checked after the command line overrides:
// telemetry rate >= kMinTelemetryRateHz, remote commanding needs security, and
// validate_participant()'s. Throws config::ConfigError.
void validate(const TelemetryConfig& config, double control_rate_hz);

// Any participant (the controller's, a monitor's, a commander's): domain in range, udp needs
// an interface, the security directory holds every file. `source` names where the values came
// from, for the message. Throws config::ConfigError.
void validate_participant(const ParticipantConfig& participant, const std::string& source);

}  // namespace stance::telemetry
