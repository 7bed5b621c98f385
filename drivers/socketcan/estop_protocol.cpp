#include "drivers/socketcan/estop_protocol.hpp"

#include <string>

namespace stance::can::estop {

CanFrame encode_state(const NetworkLayout& l, const StateFrame& s) {
  const std::uint8_t state = s.pressed ? 0x01 : 0x00;
  return classic_frame(canopen::cob::tpdo1 + l.estop,
                       {state, static_cast<std::uint8_t>(~state), s.counter});
}

Decoded<StateFrame> decode_state(const NetworkLayout& l, const CanFrame& f) {
  using R = Decoded<StateFrame>;
  if (f.id != canopen::cob::tpdo1 + l.estop || f.extended) return R::reject("e-stop TPDO1: wrong COB-ID");
  if (std::string p = canopen::classic_shape_problem(f, 3, "e-stop TPDO1"); !p.empty()) {
    return R::reject(p);
  }
  if (static_cast<std::uint8_t>(~f.data[0]) != f.data[1]) {
    return R::reject("e-stop TPDO1: byte 1 " + hex(f.data[1]) + " is not the complement of " +
                     hex(f.data[0]));
  }
  if (f.data[0] > 0x01) return R::reject("e-stop TPDO1: unknown state " + hex(f.data[0]));
  return R::ok({f.data[0] == 0x01, f.data[2]});
}

}  // namespace stance::can::estop
