#pragma once
// Every frame of stance's documented CAN protocol (docs/can_protocol.md), explained, and every
// other frame called out: what stance-candecode prints for a candump log, and how the VM test
// checks that a real session's traffic is exactly the documented one.
#include <cstdint>
#include <map>
#include <string>

#include "drivers/socketcan/can_frame.hpp"
#include "drivers/socketcan/network_layout.hpp"

namespace stance::can {

struct FrameReport {
  bool documented = false;  // one of the protocol's messages, well-formed
  std::string kind;         // "stimulator command RPDO1", "SDO request", ... or "undocumented"
  std::string text;         // decoded fields, or why it was rejected
};

FrameReport describe_frame(const CanFrame& f, const NetworkLayout& layout);

// Totals over a log.
struct DecodeSummary {
  std::uint64_t frames = 0;
  std::uint64_t bad = 0;  // undocumented or malformed
  std::map<std::string, std::uint64_t> by_kind;
  Nanos first = 0, last = 0;
  double worst_case_bits = 0.0;  // sum of worst-case frame bits (bus_load.hpp)
  void add(const CanFrame& f, const FrameReport& r);
  // Worst-case bits per second over the log's time span (0 if it spans no time).
  double bits_per_s() const;
};

}  // namespace stance::can
