#pragma once
// The 8 data bytes of a classic frame as one little-endian 64-bit word, so PDOs that pack
// fields across byte boundaries (the stimulator's 3 channels per frame) read as a bit table:
// bit 0 is the least significant bit of data byte 0, bit 63 the most significant of byte 7.
#include <cstdint>

#include "drivers/socketcan/can_frame.hpp"

namespace stance::can {

inline std::uint64_t frame_word(const CanFrame& f) {
  std::uint64_t w = 0;
  for (std::size_t i = 0; i < 8; ++i) w |= static_cast<std::uint64_t>(f.data[i]) << (8 * i);
  return w;
}

inline void set_frame_word(CanFrame& f, std::uint64_t w) {
  for (std::size_t i = 0; i < 8; ++i) f.data[i] = static_cast<std::uint8_t>(w >> (8 * i));
}

inline std::uint32_t bits(std::uint64_t word, unsigned lsb, unsigned width) {
  return static_cast<std::uint32_t>((word >> lsb) & ((std::uint64_t{1} << width) - 1));
}

inline void put_bits(std::uint64_t& word, unsigned lsb, unsigned width, std::uint32_t value) {
  const std::uint64_t mask = ((std::uint64_t{1} << width) - 1) << lsb;
  word = (word & ~mask) | ((static_cast<std::uint64_t>(value) << lsb) & mask);
}

}  // namespace stance::can
