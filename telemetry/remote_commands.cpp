#include "telemetry/remote_commands.hpp"

#include <fastdds/dds/core/status/SubscriptionMatchedStatus.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include <atomic>
#include <cstdio>
#include <stdexcept>
#include <thread>

#include "telemetry/idl/TelemetryPubSubTypes.h"
#include "telemetry/topics.hpp"

namespace stance::telemetry {

namespace {
constexpr std::size_t kCommandQueue = 64;
using eprosima::fastrtps::types::ReturnCode_t;
}  // namespace

class RemoteCommandReader::Listener final : public dds::DataReaderListener {
 public:
  Listener() : queue_(kCommandQueue, states::Command{}) {}

  void on_data_available(dds::DataReader* reader) override {
    msg::Command sample;
    dds::SampleInfo info;
    while (reader->take_next_sample(&sample, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      received_.fetch_add(1, std::memory_order_relaxed);
      const std::string text = sample.text().to_string();
      const std::string sender = sample.sender().to_string();
      const states::ParsedCommand parsed = states::parse_command(text);
      // One producer for the ring even if Fast DDS calls from several receive threads.
      std::lock_guard lock(producer_mutex_);
      if (parsed.command) {
        std::fprintf(stderr, "remote command from %s: %s\n", sender.c_str(), text.c_str());
        if (!queue_.try_push(*parsed.command)) dropped_.fetch_add(1, std::memory_order_relaxed);
      } else {
        std::fprintf(stderr, "remote command from %s rejected: '%s': %s\n", sender.c_str(),
                     text.c_str(), parsed.error.c_str());
        states::Event e;
        e.kind = states::Event::Kind::refused;
        e.why.code = states::ReasonCode::refused_bad_argument;
        e.why.text = "remote command '" + text + "' from " + sender + ": " + parsed.error;
        e.command = text;
        rejections_.push_back(std::move(e));
      }
    }
  }

  SpscRing<states::Command> queue_;
  std::mutex producer_mutex_;
  std::vector<states::Event> rejections_;  // guarded by producer_mutex_
  std::atomic<std::uint64_t> received_{0};
  std::atomic<std::uint64_t> dropped_{0};
};

RemoteCommandReader::RemoteCommandReader(Participant& participant)
    : listener_(std::make_unique<Listener>()), subscriber_(&participant.subscriber()) {
  reader_ = participant.create_reader<msg::CommandPubSubType>(topic::kCommand,
                                                              command_reader_qos(), listener_.get());
  if (!reader_) {
    throw std::runtime_error(std::string("cannot subscribe ") + topic::kCommand +
                             ": access control does not permit this identity to read commands");
  }
}

RemoteCommandReader::~RemoteCommandReader() {
  // Deleting the reader first: its listener must not be called once it is gone.
  subscriber_->delete_datareader(reader_);
}

std::optional<states::Command> RemoteCommandReader::poll() {
  states::Command c;
  if (listener_->queue_.try_pop(c)) return c;
  return std::nullopt;
}

std::vector<states::Event> RemoteCommandReader::take_rejections() {
  std::lock_guard lock(listener_->producer_mutex_);
  return std::exchange(listener_->rejections_, {});
}

std::uint64_t RemoteCommandReader::received() const { return listener_->received_.load(); }
std::uint64_t RemoteCommandReader::dropped() const { return listener_->dropped_.load(); }

std::string to_string(SendResult r) {
  switch (r) {
    case SendResult::acknowledged: return "acknowledged";
    case SendResult::not_permitted: return "not_permitted";
    case SendResult::no_controller: return "no_controller";
    case SendResult::write_failed: return "write_failed";
    case SendResult::not_acknowledged: return "not_acknowledged";
  }
  return "unknown";
}

SendResult send_command(Participant& participant, const std::string& sender,
                        const std::string& text, std::chrono::milliseconds match_timeout) {
  dds::DataWriter* writer =
      participant.create_writer<msg::CommandPubSubType>(topic::kCommand, command_writer_qos());
  if (!writer) return SendResult::not_permitted;
  const auto deadline = std::chrono::steady_clock::now() + match_timeout;
  dds::PublicationMatchedStatus status;
  while (writer->get_publication_matched_status(status) == ReturnCode_t::RETCODE_OK &&
         status.current_count == 0) {
    if (std::chrono::steady_clock::now() >= deadline) return SendResult::no_controller;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  msg::Command c;
  c.seq(1);
  c.sender(sender);
  c.text(text);
  if (!writer->write(&c)) return SendResult::write_failed;
  const eprosima::fastrtps::Duration_t wait(static_cast<std::int32_t>(match_timeout.count() / 1000),
                                            static_cast<std::uint32_t>(match_timeout.count() % 1000) *
                                                1'000'000u);
  return writer->wait_for_acknowledgments(wait) == ReturnCode_t::RETCODE_OK
             ? SendResult::acknowledged
             : SendResult::not_acknowledged;
}

}  // namespace stance::telemetry
