#include "drivers/socketcan/can_frame.hpp"

#include <cstdio>
#include <stdexcept>

namespace stance::can {

bool valid_fd_length(std::size_t len) {
  switch (len) {
    case 0: case 1: case 2: case 3: case 4: case 5: case 6: case 7: case 8:
    case 12: case 16: case 20: case 24: case 32: case 48: case 64:
      return true;
    default:
      return false;
  }
}

CanFrame classic_frame(std::uint32_t id, std::span<const std::uint8_t> bytes) {
  if (id > kStandardIdMask) {
    throw std::invalid_argument("CAN frame: standard identifier " + std::to_string(id) +
                                " is over 0x7FF");
  }
  if (bytes.size() > kClassicMaxLen) {
    throw std::invalid_argument("CAN frame: classic frame cannot carry " +
                                std::to_string(bytes.size()) + " bytes (at most 8)");
  }
  CanFrame f;
  f.id = id;
  f.len = static_cast<std::uint8_t>(bytes.size());
  for (std::size_t i = 0; i < bytes.size(); ++i) f.data[i] = bytes[i];
  return f;
}

CanFrame classic_frame(std::uint32_t id, std::initializer_list<std::uint8_t> bytes) {
  return classic_frame(id, std::span<const std::uint8_t>(bytes.begin(), bytes.size()));
}

std::string frame_problem(const CanFrame& f) {
  if (f.error) {
    if (f.fd || f.remote || f.extended) return "error frame with FD, remote or extended flag";
    if (f.id > kExtendedIdMask) return "error class bits beyond 29 bits";
    if (f.len != 8) return "error frame must carry 8 data bytes";
    return {};
  }
  if (f.id > (f.extended ? kExtendedIdMask : kStandardIdMask)) {
    return std::string(f.extended ? "extended" : "standard") + " identifier out of range";
  }
  if (f.fd) {
    if (f.remote) return "CAN FD has no remote frames";
    if (!valid_fd_length(f.len)) return "CAN FD length " + std::to_string(f.len) + " not allowed";
    return {};
  }
  if (f.brs || f.esi) return "BRS/ESI flags on a classic frame";
  if (f.len > kClassicMaxLen) return "classic frame longer than 8 bytes";
  return {};
}

bool same_wire_content(const CanFrame& a, const CanFrame& b) {
  if (a.id != b.id || a.extended != b.extended || a.remote != b.remote || a.fd != b.fd ||
      a.brs != b.brs || a.esi != b.esi || a.error != b.error || a.len != b.len) {
    return false;
  }
  if (a.remote) return true;  // a remote frame's DLC carries no data
  for (std::size_t i = 0; i < a.len; ++i) {
    if (a.data[i] != b.data[i]) return false;
  }
  return true;
}

std::string hex(std::uint32_t v, int digits) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "0x%0*X", digits, static_cast<unsigned>(v));
  return buf;
}

std::uint16_t get_u16(const CanFrame& f, std::size_t at) {
  return static_cast<std::uint16_t>(f.data[at] | (f.data[at + 1] << 8));
}
std::int16_t get_i16(const CanFrame& f, std::size_t at) {
  return static_cast<std::int16_t>(get_u16(f, at));
}
std::uint32_t get_u32(const CanFrame& f, std::size_t at) {
  return static_cast<std::uint32_t>(f.data[at]) | (static_cast<std::uint32_t>(f.data[at + 1]) << 8) |
         (static_cast<std::uint32_t>(f.data[at + 2]) << 16) |
         (static_cast<std::uint32_t>(f.data[at + 3]) << 24);
}
void put_u16(CanFrame& f, std::size_t at, std::uint16_t v) {
  f.data[at] = static_cast<std::uint8_t>(v & 0xFF);
  f.data[at + 1] = static_cast<std::uint8_t>(v >> 8);
}
void put_i16(CanFrame& f, std::size_t at, std::int16_t v) {
  put_u16(f, at, static_cast<std::uint16_t>(v));
}
void put_u32(CanFrame& f, std::size_t at, std::uint32_t v) {
  for (std::size_t i = 0; i < 4; ++i) f.data[at + i] = static_cast<std::uint8_t>(v >> (8 * i));
}

}  // namespace stance::can
