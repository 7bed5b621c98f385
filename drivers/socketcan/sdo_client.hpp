#pragma once
// The client side of expedited SDO for one server node: a queue of transfers, one in flight
// at a time (CiA 301 allows one outstanding request per server), a timeout, and outcomes the
// driver acts on. Pure: time is passed in and frames are returned, not sent.
#include <cstdint>
#include <deque>
#include <optional>
#include <string>

#include "drivers/socketcan/canopen_sdo.hpp"

namespace stance::can::canopen {

struct SdoTransfer {
  bool write = false;
  SdoAddress address;
  std::uint32_t value = 0;  // write: the data
  std::uint8_t size = 0;    // write: 1..4 bytes
  std::string purpose;      // for messages: "set torque slope"
  std::uint64_t tag = 0;    // the caller's, to find this transfer's outcome
};

struct SdoOutcome {
  SdoTransfer transfer;
  bool ok = false;
  std::uint32_t value = 0;  // read: the data
  std::uint8_t size = 0;    // read: its size
  std::uint32_t abort_code = 0;  // when the server aborted
  std::string error;        // why not ok: abort text, timeout, or mismatched response
};

class SdoClient {
 public:
  SdoClient(NodeId server, Nanos timeout);

  void enqueue(SdoTransfer t);
  // Drops every queued transfer (the one in flight still completes or times out).
  void clear_queue() { queue_.clear(); }
  bool idle() const { return !in_flight_ && queue_.empty(); }
  bool in_flight() const { return in_flight_.has_value(); }
  std::size_t queued() const { return queue_.size(); }

  // The request to send now, if none is in flight and one is queued.
  std::optional<CanFrame> next_frame(Nanos now);
  // Feeds a frame received on 0x580 + server. An outcome when it completes the transfer in
  // flight. `error` is set (and nothing completes) for a malformed frame or a response to no
  // request; a response for another object is an error outcome of the transfer in flight.
  std::optional<SdoOutcome> on_response(const CanFrame& f, std::string& error);
  // The transfer in flight, failed, once it has waited longer than the timeout.
  std::optional<SdoOutcome> check_timeout(Nanos now);
  // Fails the transfer in flight at once (its request could not be sent).
  std::optional<SdoOutcome> fail_in_flight(std::string why);

  NodeId server() const { return server_; }

 private:
  NodeId server_;
  Nanos timeout_;
  std::deque<SdoTransfer> queue_;
  std::optional<SdoTransfer> in_flight_;
  Nanos sent_at_ = 0;
};

}  // namespace stance::can::canopen
