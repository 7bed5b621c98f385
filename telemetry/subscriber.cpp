#include "telemetry/subscriber.hpp"

#include <fastdds/dds/core/status/SubscriptionMatchedStatus.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include <mutex>
#include <stdexcept>
#include <string>

#include "telemetry/topics.hpp"

namespace stance::telemetry {

namespace {
using eprosima::fastrtps::types::ReturnCode_t;
}  // namespace

// A reader and its listener (TypedSlot below).
class TelemetrySubscriber::ReaderSlot {
 public:
  virtual ~ReaderSlot() = default;
  dds::DataReader* reader = nullptr;
};

namespace {

// The listener takes every sample and hands it to the handler, one call at a time.
template <class Msg>
class HandlerListener final : public dds::DataReaderListener {
 public:
  explicit HandlerListener(std::function<void(const Msg&)> handler)
      : handler_(std::move(handler)) {}
  void on_data_available(dds::DataReader* reader) override {
    std::lock_guard lock(mutex_);
    dds::SampleInfo info;
    while (reader->take_next_sample(&sample_, &info) == ReturnCode_t::RETCODE_OK) {
      if (info.valid_data) handler_(sample_);
    }
  }

 private:
  std::function<void(const Msg&)> handler_;
  std::mutex mutex_;
  Msg sample_;
};

template <class Msg>
class TypedSlot final : public TelemetrySubscriber::ReaderSlot {
 public:
  explicit TypedSlot(std::function<void(const Msg&)> handler) : listener(std::move(handler)) {}
  ~TypedSlot() override {
    // The reader goes first: its listener must not run once it is destroyed.
    if (reader) subscriber->delete_datareader(reader);
  }
  HandlerListener<Msg> listener;
  dds::Subscriber* subscriber = nullptr;
};

template <class Msg, class PubSubType>
std::unique_ptr<TelemetrySubscriber::ReaderSlot> make_slot(
    Participant& p, const char* topic_name, const DataReaderQos& qos,
    std::function<void(const Msg&)> handler) {
  auto slot = std::make_unique<TypedSlot<Msg>>(std::move(handler));
  slot->subscriber = &p.subscriber();
  slot->reader = p.create_reader<PubSubType>(topic_name, qos, &slot->listener);
  if (!slot->reader) {
    throw std::runtime_error(std::string("cannot subscribe ") + topic_name +
                             (p.config().security.enabled()
                                  ? ": access control does not permit this identity to read it"
                                  : ""));
  }
  return slot;
}

}  // namespace

TelemetrySubscriber::TelemetrySubscriber(const ParticipantConfig& config,
                                         SubscriberHandlers h)
    : participant_(std::make_unique<Participant>(config)) {
  Participant& p = *participant_;
  if (h.profile) {
    readers_.push_back(make_slot<msg::Profile, msg::ProfilePubSubType>(
        p, topic::kProfile, latched_reader_qos(1), std::move(h.profile)));
  }
  if (h.state) {
    readers_.push_back(make_slot<msg::SupervisorState, msg::SupervisorStatePubSubType>(
        p, topic::kState, latched_reader_qos(kEventReaderDepth), std::move(h.state)));
  }
  if (h.event) {
    readers_.push_back(make_slot<msg::Event, msg::EventPubSubType>(
        p, topic::kEvents, latched_reader_qos(kEventReaderDepth), std::move(h.event)));
  }
  if (h.display) {
    readers_.push_back(make_slot<msg::DisplayState, msg::DisplayStatePubSubType>(
        p, topic::kDisplay, latched_reader_qos(1), std::move(h.display)));
  }
  if (h.frame) {
    readers_.push_back(make_slot<msg::DisplayFrame, msg::DisplayFramePubSubType>(
        p, topic::kDisplayJpeg, latched_reader_qos(1), std::move(h.frame)));
  }
  if (h.telemetry) {
    readers_.push_back(make_slot<msg::Telemetry, msg::TelemetryPubSubType>(
        p, topic::kTelemetry, telemetry_reader_qos(), std::move(h.telemetry)));
    telemetry_reader_ = readers_.back()->reader;
  }
}

TelemetrySubscriber::~TelemetrySubscriber() {
  readers_.clear();
  participant_.reset();
}

int TelemetrySubscriber::telemetry_publishers() const {
  if (!telemetry_reader_) return 0;
  dds::SubscriptionMatchedStatus status;
  telemetry_reader_->get_subscription_matched_status(status);
  return status.current_count;
}

}  // namespace stance::telemetry
