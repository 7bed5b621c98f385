#pragma once
// The bus state of our CAN controller as SocketCAN reports it: error frames (CAN_ERR_FLAG)
// whose class bits say what happened (<linux/can/error.h>). ISO 11898-1 fault confinement:
// error active (ok) -> error passive when an error counter reaches 128 -> bus-off when the
// transmit counter passes 255; the driver's restart (or `ip link set ... type can restart`)
// brings it back. A vcan interface has no controller, so tests inject these frames.
#include <cstdint>
#include <string>
#include <string_view>

#include "drivers/socketcan/can_frame.hpp"

namespace stance::can {

enum class BusState : std::uint8_t { ok, error_passive, bus_off };
std::string_view to_string(BusState s);

// What one error frame says, in words (for logs and stance-candecode).
std::string describe_error_frame(const CanFrame& f);

class BusStateTracker {
 public:
  // Updates the state from one error frame; non-error frames are ignored. Returns true when
  // the state changed.
  bool on_error_frame(const CanFrame& f);

  BusState state() const { return state_; }
  std::uint64_t error_frames() const { return error_frames_; }
  std::uint64_t warnings() const { return warnings_; }       // error-warning level reached
  std::uint64_t overflows() const { return overflows_; }     // controller rx/tx overflow
  std::uint64_t bus_off_events() const { return bus_off_events_; }
  // The last state change, in words ("bus-off (CAN_ERR_BUSOFF)", ...).
  const std::string& last_change() const { return last_change_; }

 private:
  BusState state_ = BusState::ok;
  std::uint64_t error_frames_ = 0;
  std::uint64_t warnings_ = 0;
  std::uint64_t overflows_ = 0;
  std::uint64_t bus_off_events_ = 0;
  std::string last_change_;
};

}  // namespace stance::can
