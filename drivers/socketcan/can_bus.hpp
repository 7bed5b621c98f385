#pragma once
// The one bus abstraction every CAN driver and device simulator talks through: send,
// non-blocking receive, receive filters, error frames and the bus state they imply, and the
// bus's clock (receive timestamps and protocol timeouts use it). SocketCanBus is a raw
// AF_CAN socket; InProcessBus connects endpoints inside one process for unit tests.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/time.hpp"
#include "drivers/socketcan/bus_state.hpp"
#include "drivers/socketcan/can_frame.hpp"

namespace stance::can {

// A data frame passes when (frame.id & mask) == (id & mask) and its format (standard or
// extended) matches: the kernel's struct can_filter without the flag bits.
struct CanFilter {
  std::uint32_t id = 0;
  std::uint32_t mask = 0;
  bool extended = false;
  bool matches(const CanFrame& f) const;
};

struct IoStatus {
  bool ok = true;
  std::string error;  // why not, when !ok
  explicit operator bool() const { return ok; }
  static IoStatus failure(std::string why) { return {false, std::move(why)}; }
};

struct BusCounters {
  std::uint64_t tx_frames = 0;
  std::uint64_t tx_refused = 0;  // send() returned an error
  std::uint64_t rx_frames = 0;   // data and remote frames
  std::uint64_t rx_error_frames = 0;
};

class CanBus {
 public:
  CanBus() = default;
  CanBus(const CanBus&) = delete;
  CanBus& operator=(const CanBus&) = delete;
  virtual ~CanBus() = default;

  // Non-blocking. Refused with a reason for a malformed frame, an FD frame on a classic-only
  // bus, a full transmit queue, or while bus-off (a bus-off controller does not transmit).
  // Error frames (fault injection on a bus without a controller) are always passed on.
  IoStatus send(const CanFrame& f);
  // Non-blocking: the next received frame, data or error, or nothing. Error frames update
  // state() before they are returned.
  std::optional<CanFrame> receive();
  // Waits up to `timeout` for something to receive. False when nothing came.
  virtual bool wait_readable(Nanos timeout) = 0;
  // Data frames are received only if they match one of the filters (all when empty).
  // Error frames are always received.
  virtual IoStatus set_filters(const std::vector<CanFilter>& filters) = 0;
  // The clock of receive timestamps and of every protocol timeout on this bus.
  virtual Nanos now() const = 0;
  virtual std::string_view name() const = 0;
  virtual bool fd_capable() const = 0;

  BusState state() const { return tracker_.state(); }
  const BusStateTracker& tracker() const { return tracker_; }
  const BusCounters& counters() const { return counters_; }

 protected:
  virtual IoStatus do_send(const CanFrame& f) = 0;
  virtual std::optional<CanFrame> do_receive() = 0;

 private:
  BusStateTracker tracker_;
  BusCounters counters_;
};

}  // namespace stance::can
