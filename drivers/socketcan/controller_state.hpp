#pragma once
// The controller's own TPDO1 (0x180 + controller node; docs/can_protocol.md, "Controller"):
// the supervisor's state for every node that wants it (a display, the button box's lamp, the
// device simulators, which play the staff who help the subject up and down with the ramps).
// Sent on every change and every NetworkLayout::controller_state_period, 8 bytes:
//   byte 0 state: 0 sit, 1 stand, 2 lean-target, 3 perturbed, 4 recovery, 5 fault
//   byte 1 bit 0 ramp running, bit 1 ramping stimulation to zero, bit 2 feedback on,
//          bit 3 reserved 0, bits 4-7 ramp counter (+1 at every ramp start, mod 16)
//   bytes 2-3 ramp duration, ms (u16); bytes 4-5 / 6-7 CoP target x / y, 0.1 mm (i16)
#include <cstdint>

#include "core/geometry.hpp"
#include "drivers/socketcan/canopen.hpp"
#include "drivers/socketcan/network_layout.hpp"

namespace stance::can {

struct ControllerState {
  std::uint8_t state = 0;  // states::State's value
  bool ramp = false;
  bool ramp_to_zero = false;
  bool feedback_on = false;
  std::uint8_t ramp_counter = 0;  // 0..15
  std::uint16_t ramp_ms = 0;
  Vec2 target_mm{};
};
bool operator==(const ControllerState& a, const ControllerState& b);
constexpr std::uint8_t kControllerStateCount = 6;

CanFrame encode_controller_state(const NetworkLayout& l, const ControllerState& s);
Decoded<ControllerState> decode_controller_state(const NetworkLayout& l, const CanFrame& f);

}  // namespace stance::can
