#pragma once
// The live source of stance-display: subscribes rt/stance/display (reliable, transient-local,
// keep last 1: a display started after stance gets the current state at once) through the
// telemetry room's TelemetrySubscriber and hands each sample, converted to the plain
// DisplayState, to a latest-value mailbox. Compiled into stance-display only, so that the
// stance_display library stays free of DDS.
#include <memory>

#include "telemetry/display/state_source.hpp"
#include "telemetry/subscriber.hpp"
#include "telemetry/telemetry_config.hpp"

namespace stance::display {

class DdsDisplaySource final : public DisplayStateSource {
 public:
  // Throws std::runtime_error when the participant or the reader cannot be created.
  explicit DdsDisplaySource(const telemetry::ParticipantConfig& config);

  std::optional<DisplayState> next() override { return mailbox_.next(); }
  bool finished() const override { return false; }
  std::string describe() const override { return mailbox_.describe(); }
  std::uint64_t received() const { return mailbox_.received(); }

 private:
  // Declared first so it is destroyed last: the subscriber's handler writes into it until
  // the subscriber is gone.
  LatestStateSource mailbox_;
  std::unique_ptr<telemetry::TelemetrySubscriber> subscriber_;
};

}  // namespace stance::display
