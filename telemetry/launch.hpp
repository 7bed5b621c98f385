#pragma once
// How an executable turns its command line into a running TelemetryPublisher: the config file
// (config/telemetry.toml unless one is named), then the command-line overrides, then
// validate() against the loop rate. All of it happens before the loop starts, so a refused
// configuration (remote commanding without DDS Security, a rate below 50 Hz) means nothing
// was started.
#include <memory>
#include <optional>
#include <string>

#include "config/profile.hpp"
#include "telemetry/telemetry_config.hpp"
#include "telemetry/telemetry_publisher.hpp"

namespace stance::telemetry {

// Throws config::ConfigError naming every problem.
TelemetryConfig resolve_telemetry_config(const TelemetryOverrides& overrides,
                                         double control_rate_hz);

// nullptr when the config disables telemetry; else a running publisher (which has already
// published the profile). Prints one line to stderr saying what it joined.
std::unique_ptr<TelemetryPublisher> start_telemetry(const TelemetryConfig& config,
                                                    const config::Profile& profile);

}  // namespace stance::telemetry
