#pragma once
// The text forms of can-utils: the compact frame `ID#DATA` that cansend takes and candump
// prints, and a line of `candump -L` (`(seconds.micros) iface ID#DATA`). Tests build frames
// from these strings (byte vectors as CiA 301/402 print them), and the VM test decodes the
// candump log of a real session with them.
//   123#DEADBEEF       standard id (3 hex digits), classic data (0-8 bytes, '.' may separate)
//   12345678#00        extended id (8 hex digits)
//   20000004#00...     8 hex digits with CAN_ERR_FLAG (0x20000000): an error frame
//   123#R  123#R4      remote frame (optional length digit)
//   123##1AABB         CAN FD: one hex digit of flags (1 = BRS, 2 = ESI) then the data
#include <optional>
#include <string>
#include <string_view>

#include "drivers/socketcan/can_frame.hpp"

namespace stance::can {

struct ParsedFrame {
  std::optional<CanFrame> frame;
  std::string error;  // names what was wrong when frame is empty
};

ParsedFrame parse_compact_frame(std::string_view text);

struct CandumpLine {
  std::optional<CanFrame> frame;  // timestamp from the line's (seconds.micros)
  std::string interface;
  std::string error;
};

// One line of `candump -L`. Blank lines and lines starting with '#' give an empty frame and
// an empty error: the caller skips them.
CandumpLine parse_candump_line(std::string_view line);

// The compact form, as candump prints it (upper-case hex, no separators).
std::string to_compact(const CanFrame& f);

// Throws std::invalid_argument with the parse error: for tests and literals only.
CanFrame frame_from_compact(std::string_view text);

}  // namespace stance::can
