#pragma once
// Bus load of stance's CAN protocol (docs/can_protocol.md, "Bus load"), worst case: every
// classic frame with its maximum stuff bits (Davis, Burns, Bril, Lukkien 2007, "Controller Area
// Network (CAN) schedulability analysis: refuted, revisited and revised", eq. 2:
// C = 8s + g + 13 + floor((g + 8s - 1) / 4) bits, g = 34 for 11-bit ids, 54 for 29-bit ids,
// including the 3-bit interframe space), every periodic message at its configured rate and
// the event messages at their worst rate (the controller state at every tick, as during a
// ramp).
#include <string>
#include <vector>

#include "drivers/socketcan/network_layout.hpp"

namespace stance::can {

constexpr int classic_frame_bits_worst_case(int data_bytes, bool extended = false) {
  const int g = extended ? 54 : 34;
  return 8 * data_bytes + g + 13 + (g + 8 * data_bytes - 1) / 4;
}

struct LoadRow {
  std::string message;
  int data_bytes = 0;
  double frames_per_s = 0.0;
  double bits_per_s = 0.0;
};

struct BusLoad {
  std::vector<LoadRow> rows;
  double bits_per_s = 0.0;
  double fraction(double bitrate) const { return bits_per_s / bitrate; }
};

constexpr double kBitrate = 1e6;        // stance's bus: 1 Mbit/s
constexpr double kMaxLoadFraction = 0.5;  // headroom for retransmissions and latency

// The load at control (= SYNC = sensor) rate `rate_hz`.
BusLoad protocol_bus_load(const NetworkLayout& layout, double rate_hz);
// Empty when the load is under kMaxLoadFraction at 1 Mbit/s; else the load and what to do.
std::string bus_load_problem(const NetworkLayout& layout, double rate_hz);
// The table as text (docs/can_protocol.md is generated from the same numbers).
std::string format_bus_load(const BusLoad& load, double bitrate = kBitrate);

}  // namespace stance::can
