#pragma once
// CRC-8 with polynomial 0x2F, init 0xFF, final xor 0xFF (AUTOSAR "CRC8H2F"; check value 0xDF
// over "123456789"): Hamming distance 4 up to 119 data bits, so every 1-3 bit corruption of a
// sensor PDO is caught on top of CAN's own CRC (which a gateway or a buggy stack bypasses).
#include <cstdint>
#include <span>

namespace stance::can {

constexpr std::uint8_t crc8_h2f(std::span<const std::uint8_t> bytes) {
  std::uint8_t crc = 0xFF;
  for (std::uint8_t b : bytes) {
    crc ^= b;
    for (int i = 0; i < 8; ++i) {
      crc = static_cast<std::uint8_t>((crc & 0x80) ? (crc << 1) ^ 0x2F : crc << 1);
    }
  }
  return static_cast<std::uint8_t>(crc ^ 0xFF);
}

}  // namespace stance::can
