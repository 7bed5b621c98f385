#include "drivers/socketcan/controller_state.hpp"

#include <cmath>
#include <string>

namespace stance::can {

namespace {
std::int16_t to_tenth_mm(double mm) {
  const double c = std::round(mm * 10.0);
  return static_cast<std::int16_t>(c > 32767 ? 32767 : (c < -32768 ? -32768 : c));
}
}  // namespace

bool operator==(const ControllerState& a, const ControllerState& b) {
  return a.state == b.state && a.ramp == b.ramp && a.ramp_to_zero == b.ramp_to_zero &&
         a.feedback_on == b.feedback_on && a.ramp_counter == b.ramp_counter &&
         a.ramp_ms == b.ramp_ms && a.target_mm.x == b.target_mm.x && a.target_mm.y == b.target_mm.y;
}

CanFrame encode_controller_state(const NetworkLayout& l, const ControllerState& s) {
  CanFrame f = classic_frame(canopen::cob::tpdo1 + l.controller, {0, 0, 0, 0, 0, 0, 0, 0});
  f.data[0] = s.state;
  f.data[1] = static_cast<std::uint8_t>((s.ramp ? 0x01 : 0) | (s.ramp_to_zero ? 0x02 : 0) |
                                        (s.feedback_on ? 0x04 : 0) | ((s.ramp_counter & 0x0F) << 4));
  put_u16(f, 2, s.ramp_ms);
  put_i16(f, 4, to_tenth_mm(s.target_mm.x));
  put_i16(f, 6, to_tenth_mm(s.target_mm.y));
  return f;
}

Decoded<ControllerState> decode_controller_state(const NetworkLayout& l, const CanFrame& f) {
  using R = Decoded<ControllerState>;
  if (f.id != canopen::cob::tpdo1 + l.controller || f.extended) {
    return R::reject("controller TPDO1: wrong COB-ID");
  }
  if (std::string p = canopen::classic_shape_problem(f, 8, "controller TPDO1"); !p.empty()) {
    return R::reject(p);
  }
  if (f.data[0] >= kControllerStateCount) {
    return R::reject("controller TPDO1: unknown state " + std::to_string(f.data[0]));
  }
  if ((f.data[1] & 0x08) != 0) return R::reject("controller TPDO1: reserved bit 3 set");
  ControllerState s;
  s.state = f.data[0];
  s.ramp = (f.data[1] & 0x01) != 0;
  s.ramp_to_zero = (f.data[1] & 0x02) != 0;
  s.feedback_on = (f.data[1] & 0x04) != 0;
  s.ramp_counter = static_cast<std::uint8_t>(f.data[1] >> 4);
  s.ramp_ms = get_u16(f, 2);
  s.target_mm = {get_i16(f, 4) / 10.0, get_i16(f, 6) / 10.0};
  return R::ok(s);
}

}  // namespace stance::can
