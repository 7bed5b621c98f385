#include "drivers/socketcan/canopen_emcy.hpp"

namespace stance::can::canopen {

CanFrame encode_emcy(const Emergency& e) {
  CanFrame f = classic_frame(cob::emcy + e.node, {0, 0, 0, 0, 0, 0, 0, 0});
  put_u16(f, 0, e.code);
  f.data[2] = e.error_register;
  for (std::size_t i = 0; i < 5; ++i) f.data[3 + i] = e.manufacturer[i];
  return f;
}

Decoded<Emergency> decode_emcy(const CanFrame& f) {
  using R = Decoded<Emergency>;
  const std::optional<NodeId> node = node_of(f, cob::emcy);
  if (!node) return R::reject("EMCY: COB-ID outside 0x081-0x0FF");
  if (std::string p = classic_shape_problem(f, 8, "EMCY"); !p.empty()) return R::reject(p);
  Emergency e;
  e.node = *node;
  e.code = get_u16(f, 0);
  e.error_register = f.data[2];
  for (std::size_t i = 0; i < 5; ++i) e.manufacturer[i] = f.data[3 + i];
  // CiA 301 sets the register's generic bit with every error, but an EMCY without it still
  // reports a fault: rejecting it would hide the fault, so only the shape is checked.
  return R::ok(e);
}

std::string describe_emcy_code(std::uint16_t code) {
  switch (code) {
    case 0x0000: return "error reset or no error";
    case 0x2310: return "continuous over-current, device output side";
    case 0x2320: return "short circuit, device output side";
    case 0x3210: return "DC link over-voltage";
    case 0x3220: return "DC link under-voltage";
    case 0x4310: return "drive temperature too high";
    case 0x5530: return "data storage (EEPROM) error";
    case 0x7121: return "motor blocked";
    case 0x7305: return "incremental sensor (encoder) fault";
    case 0x8110: return "CAN overrun (objects lost)";
    case 0x8120: return "CAN in error passive mode";
    case 0x8130: return "life guard or heartbeat error";
    case 0x8140: return "recovered from bus-off";
    case 0x8611: return "following error";
    case 0xFF10: return "stimulator: electrode error (impedance out of range)";
    case 0xFF20: return "stimulator: output error (delivered current differs from command)";
    default: break;
  }
  switch (code >> 12) {
    case 0x1: return "generic error";
    case 0x2: return "current";
    case 0x3: return "voltage";
    case 0x4: return "temperature";
    case 0x5: return "device hardware";
    case 0x6: return "device software";
    case 0x7: return "additional modules";
    case 0x8: return "monitoring";
    case 0x9: return "external error";
    case 0xF: return code >= 0xFF00 ? "device specific" : "additional functions";
    default: return "unknown error class";
  }
}

}  // namespace stance::can::canopen
