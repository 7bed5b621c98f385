#pragma once
// CANopen emergency messages (CiA 301 §7.2.7): 0x080 + node, 8 bytes:
//   bytes 0-1 error code (LE), byte 2 error register (object 0x1001), bytes 3-7 manufacturer
//   specific. Error code 0x0000 is "error reset / no error": the fault has gone.
#include <array>
#include <cstdint>
#include <string>

#include "drivers/socketcan/canopen.hpp"

namespace stance::can::canopen {

// Error register bits (CiA 301 object 0x1001).
namespace error_register {
constexpr std::uint8_t generic = 0x01;
constexpr std::uint8_t current = 0x02;
constexpr std::uint8_t voltage = 0x04;
constexpr std::uint8_t temperature = 0x08;
constexpr std::uint8_t communication = 0x10;
constexpr std::uint8_t device_profile = 0x20;
constexpr std::uint8_t manufacturer = 0x80;
}  // namespace error_register

struct Emergency {
  NodeId node = 0;
  std::uint16_t code = 0;
  std::uint8_t error_register = 0;
  std::array<std::uint8_t, 5> manufacturer{};
  bool is_reset() const { return code == 0x0000; }
};

CanFrame encode_emcy(const Emergency& e);
Decoded<Emergency> decode_emcy(const CanFrame& f);

// CiA 301 Table 21 class of an error code ("current, device output side", "monitoring:
// heartbeat error", ...), plus the exact meaning of the codes stance's devices send.
std::string describe_emcy_code(std::uint16_t code);

}  // namespace stance::can::canopen
