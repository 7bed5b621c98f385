#pragma once
// One node's connection to the bus: frames received are dispatched by COB-ID to the handlers
// registered for them; error frames update the bus state; anything nobody registered (an
// undocumented frame) and anything a handler's decoder rejected is counted and logged in
// ProtocolErrors and goes no further. The controller's CAN drivers share one endpoint; the
// device simulators share another.
#include <cstdint>
#include <deque>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "drivers/socketcan/can_bus.hpp"

namespace stance::can {

class ProtocolErrors {
 public:
  using Sink = std::function<void(const std::string&)>;
  // Counts a rejected frame and keeps "t=<ms> <frame>: <reason>" among the recent messages.
  void reject(Nanos t, const CanFrame& f, std::string_view reason);
  std::uint64_t total() const { return total_; }
  std::uint64_t undocumented() const { return undocumented_; }
  const std::deque<std::string>& recent() const { return recent_; }
  // Where messages are also written as they happen (e.g. stderr); none by default.
  void set_sink(Sink sink) { sink_ = std::move(sink); }
  void count_undocumented() { ++undocumented_; }

 private:
  static constexpr std::size_t kRecent = 32;
  std::uint64_t total_ = 0;
  std::uint64_t undocumented_ = 0;
  std::deque<std::string> recent_;
  Sink sink_;
};

class CanEndpoint {
 public:
  using Handler = std::function<void(const CanFrame&)>;
  explicit CanEndpoint(CanBus& bus) : bus_(bus) {}
  CanEndpoint(const CanEndpoint&) = delete;
  CanEndpoint& operator=(const CanEndpoint&) = delete;

  // Several handlers may share an id (NMT reaches every node of a simulator process).
  void on(std::uint32_t cob_id, Handler h);
  void on_error_frame(Handler h) { error_handlers_.push_back(std::move(h)); }

  // Receives and dispatches every pending frame; returns how many.
  std::size_t poll();
  IoStatus send(const CanFrame& f);
  // Polls until done() or `timeout` has passed on the bus clock, waiting on the bus in slices
  // of at most 1 ms. True when done() became true.
  bool await(const std::function<bool()>& done, Nanos timeout);

  // The decoder of a registered frame rejected it: counted and logged.
  void reject(const CanFrame& f, std::string_view reason) { errors_.reject(now(), f, reason); }

  Nanos now() const { return bus_.now(); }
  CanBus& bus() { return bus_; }
  const CanBus& bus() const { return bus_; }
  ProtocolErrors& errors() { return errors_; }
  const ProtocolErrors& errors() const { return errors_; }
  std::uint64_t tx_failures() const { return tx_failures_; }
  const std::string& last_tx_error() const { return last_tx_error_; }

 private:
  CanBus& bus_;
  std::map<std::uint32_t, std::vector<Handler>> handlers_;
  std::vector<Handler> error_handlers_;
  ProtocolErrors errors_;
  std::uint64_t tx_failures_ = 0;
  std::string last_tx_error_;
};

}  // namespace stance::can
