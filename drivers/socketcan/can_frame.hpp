#pragma once
// One CAN frame as the rest of stance sees it, independent of the kernel's struct can_frame /
// canfd_frame: classic (0-8 data bytes) or CAN FD (0-64 bytes in the FD length steps), data
// or remote, or an error frame (Linux SocketCAN reports controller and bus errors as frames
// with CAN_ERR_FLAG; their class bits are in `id`, details in the data bytes, see
// <linux/can/error.h>). Every frame carries the time it was received, on the bus's clock.
#include <array>
#include <cstdint>
#include <initializer_list>
#include <span>
#include <string>

#include "core/time.hpp"

namespace stance::can {

constexpr std::size_t kClassicMaxLen = 8;
constexpr std::size_t kFdMaxLen = 64;
constexpr std::uint32_t kStandardIdMask = 0x7FF;
constexpr std::uint32_t kExtendedIdMask = 0x1FFFFFFF;

// True for the lengths a CAN FD frame can carry: 0-8, 12, 16, 20, 24, 32, 48, 64.
bool valid_fd_length(std::size_t len);

struct CanFrame {
  std::uint32_t id = 0;    // 11-bit (standard) or 29-bit (extended); error class bits if error
  bool extended = false;
  bool remote = false;     // RTR: classic only
  bool fd = false;         // CAN FD frame
  bool brs = false;        // FD: bit-rate switch
  bool esi = false;        // FD: error state indicator
  bool error = false;      // SocketCAN error frame
  std::uint8_t len = 0;
  std::array<std::uint8_t, kFdMaxLen> data{};
  Nanos timestamp = 0;     // receive time on the bus's clock (0 until received)

  std::span<const std::uint8_t> payload() const { return {data.data(), len}; }
  std::uint8_t at(std::size_t i) const { return data[i]; }
};

// A classic data frame with a standard identifier. Throws std::invalid_argument for an id
// over 0x7FF or more than 8 bytes.
CanFrame classic_frame(std::uint32_t id, std::initializer_list<std::uint8_t> bytes);
CanFrame classic_frame(std::uint32_t id, std::span<const std::uint8_t> bytes);

// Empty when the frame is well-formed; otherwise why not (id too large for its format,
// length not allowed, remote FD frame, flags on an error frame...).
std::string frame_problem(const CanFrame& f);

// Bit-exact equality of what is on the wire (timestamps are ignored).
bool same_wire_content(const CanFrame& a, const CanFrame& b);

// "0x1A" style hex for messages; `digits` pads with zeros.
std::string hex(std::uint32_t v, int digits = 2);

// Little-endian field access used by every CANopen codec.
std::uint16_t get_u16(const CanFrame& f, std::size_t at);
std::int16_t get_i16(const CanFrame& f, std::size_t at);
std::uint32_t get_u32(const CanFrame& f, std::size_t at);
void put_u16(CanFrame& f, std::size_t at, std::uint16_t v);
void put_i16(CanFrame& f, std::size_t at, std::int16_t v);
void put_u32(CanFrame& f, std::size_t at, std::uint32_t v);

}  // namespace stance::can
