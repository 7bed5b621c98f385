#include "telemetry/display/dds_display_source.hpp"

#include "telemetry/display_convert.hpp"
#include "telemetry/topics.hpp"

namespace stance::display {

DdsDisplaySource::DdsDisplaySource(const telemetry::ParticipantConfig& config)
    : mailbox_(std::string("DDS ") + telemetry::topic::kDisplay + " (domain " +
               std::to_string(config.domain_id) + ", " + telemetry::to_string(config.transport) +
               ")") {
  telemetry::SubscriberHandlers handlers;
  handlers.display = [this](const msg::DisplayState& sample) {
    mailbox_.put(telemetry::to_display_state(sample));
  };
  subscriber_ = std::make_unique<telemetry::TelemetrySubscriber>(config, std::move(handlers));
}

}  // namespace stance::display
