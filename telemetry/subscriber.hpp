#pragma once
// The reading side of stance's topics, for stance-monitor, stance-display and tests: one
// participant, one reader per topic a handler is given for, with the QoS of topics.hpp.
// Handlers run on Fast DDS's threads; calls of one handler never overlap (each reader's
// handler is serialised), different handlers may run concurrently.
#include <functional>
#include <memory>
#include <vector>

#include "telemetry/idl/TelemetryPubSubTypes.h"
#include "telemetry/participant.hpp"

namespace stance::telemetry {

struct SubscriberHandlers {
  std::function<void(const msg::Telemetry&)> telemetry;
  std::function<void(const msg::SupervisorState&)> state;
  std::function<void(const msg::Event&)> event;
  std::function<void(const msg::Profile&)> profile;
  std::function<void(const msg::DisplayState&)> display;
  std::function<void(const msg::DisplayFrame&)> frame;
};

class TelemetrySubscriber {
 public:
  // Throws std::runtime_error when the participant or a reader cannot be created (with DDS
  // Security: this identity is not permitted to subscribe that topic).
  TelemetrySubscriber(const ParticipantConfig& config, SubscriberHandlers handlers);
  ~TelemetrySubscriber();  // no handler runs once this returns
  TelemetrySubscriber(const TelemetrySubscriber&) = delete;
  TelemetrySubscriber& operator=(const TelemetrySubscriber&) = delete;

  // Writers currently matched on the telemetry topic (0 when that handler was not given).
  int telemetry_publishers() const;

  class ReaderSlot;  // implementation detail: a reader and its listener

 private:
  std::unique_ptr<Participant> participant_;
  std::vector<std::unique_ptr<ReaderSlot>> readers_;
  dds::DataReader* telemetry_reader_ = nullptr;
};

}  // namespace stance::telemetry
