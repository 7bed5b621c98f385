#pragma once
// stance's e-stop node (a button box; docs/can_protocol.md, "E-stop node"): heartbeat
// 0x700 + node, and a state TPDO1 (0x180 + node) sent on every change and every
// NetworkLayout::estop_period, 3 bytes:
//   byte 0 state: 0x00 released, 0x01 pressed
//   byte 1 the bitwise complement of byte 0 (a stuck or corrupted state byte shows)
//   byte 2 a counter, +1 per transmission (a frozen sender shows)
#include <cstdint>

#include "drivers/socketcan/canopen.hpp"
#include "drivers/socketcan/network_layout.hpp"

namespace stance::can::estop {

struct StateFrame {
  bool pressed = false;
  std::uint8_t counter = 0;
};

CanFrame encode_state(const NetworkLayout& l, const StateFrame& s);
Decoded<StateFrame> decode_state(const NetworkLayout& l, const CanFrame& f);

}  // namespace stance::can::estop
