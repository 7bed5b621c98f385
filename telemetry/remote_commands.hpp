#pragma once
// Remote commanding over rt/stance/command (issue 5, "Security"). Off by default; when the
// telemetry config allows it (which validate() only accepts with DDS Security configured),
// the controller's participant subscribes the topic and the loop polls commands from here.
// Access control decides who may publish on the topic; the governance encrypts it.
#include <chrono>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "states/types.hpp"
#include "telemetry/participant.hpp"
#include "telemetry/spsc_ring.hpp"

namespace stance::telemetry {

// The controller's reader. The DDS listener thread parses each command text
// (states::parse_command) and queues it; the control loop polls without waiting.
class RemoteCommandReader {
 public:
  // Throws std::runtime_error when the reader cannot be created (access control does not
  // permit this identity to subscribe rt/stance/command).
  explicit RemoteCommandReader(Participant& participant);
  ~RemoteCommandReader();
  RemoteCommandReader(const RemoteCommandReader&) = delete;
  RemoteCommandReader& operator=(const RemoteCommandReader&) = delete;

  // Control loop: the oldest queued command, if any. Never blocks.
  std::optional<states::Command> poll();

  // Commands whose text did not parse, for the publisher to report as refused events
  // ("remote command '<text>' from <sender>: <error>"). Not for the control loop.
  std::vector<states::Event> take_rejections();

  std::uint64_t received() const;  // every command sample, parsed or not
  std::uint64_t dropped() const;   // parsed but the queue was full

 private:
  class Listener;
  std::unique_ptr<Listener> listener_;
  dds::Subscriber* subscriber_ = nullptr;
  dds::DataReader* reader_ = nullptr;
};

enum class SendResult { acknowledged, not_permitted, no_controller, write_failed, not_acknowledged };
std::string to_string(SendResult r);

// stance-command's side: creates a writer on rt/stance/command (nullptr from Fast DDS means
// access control refused it: not_permitted), waits up to `match_timeout` for a controller's
// reader to match (else no_controller), writes `text` and waits for its acknowledgment.
SendResult send_command(Participant& participant, const std::string& sender,
                        const std::string& text, std::chrono::milliseconds match_timeout);

}  // namespace stance::telemetry
