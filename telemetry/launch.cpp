#include "telemetry/launch.hpp"

#include <cstdio>

namespace stance::telemetry {

TelemetryConfig resolve_telemetry_config(const TelemetryOverrides& o, double control_rate_hz) {
  TelemetryConfig c =
      o.config_file.empty() ? load_default_telemetry_config() : load_telemetry_config(o.config_file);
  if (o.disable) c.enabled = false;
  if (o.domain_id) c.participant.domain_id = *o.domain_id;
  if (!o.security_dir.empty()) c.participant.security.directory = o.security_dir;
  if (o.allow_remote_commands) c.allow_remote_commands = true;
  validate(c, control_rate_hz);
  return c;
}

std::unique_ptr<TelemetryPublisher> start_telemetry(const TelemetryConfig& c,
                                                    const config::Profile& profile) {
  if (!c.enabled) return nullptr;
  auto publisher = std::make_unique<TelemetryPublisher>(c, profile);
  std::fprintf(stderr,
               "telemetry: DDS domain %d, transport %s, rt/stance/telemetry at %.0f Hz%s%s\n",
               c.participant.domain_id, to_string(c.participant.transport).c_str(),
               publisher->telemetry_rate_hz(), c.participant.security.enabled() ? ", DDS Security" : "",
               publisher->remote_commands_enabled() ? ", remote commands accepted" : "");
  return publisher;
}

}  // namespace stance::telemetry
