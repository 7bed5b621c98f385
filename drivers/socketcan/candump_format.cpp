#include "drivers/socketcan/candump_format.hpp"

#include <linux/can.h>
#include <linux/can/error.h>

#include <cstdio>
#include <stdexcept>

namespace stance::can {

namespace {

int hex_value(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

ParsedFrame fail(std::string why, std::string_view text) {
  return {std::nullopt, why + " in '" + std::string(text) + "'"};
}

// Hex byte pairs, optionally separated by '.', into f.data; max bytes allowed.
std::string parse_data(std::string_view s, std::size_t max, CanFrame& f) {
  std::size_t n = 0;
  std::size_t i = 0;
  while (i < s.size()) {
    if (s[i] == '.') {
      ++i;
      continue;
    }
    if (i + 1 >= s.size()) return "odd number of hex digits in the data";
    const int hi = hex_value(s[i]);
    const int lo = hex_value(s[i + 1]);
    if (hi < 0 || lo < 0) return "data is not hexadecimal";
    if (n >= max) return "more than " + std::to_string(max) + " data bytes";
    f.data[n++] = static_cast<std::uint8_t>(hi * 16 + lo);
    i += 2;
  }
  f.len = static_cast<std::uint8_t>(n);
  return {};
}

}  // namespace

ParsedFrame parse_compact_frame(std::string_view text) {
  const std::size_t hash = text.find('#');
  if (hash == std::string_view::npos) return fail("no '#' between identifier and data", text);
  const std::string_view id_text = text.substr(0, hash);
  if (id_text.size() != 3 && id_text.size() != 8) {
    return fail("identifier must be 3 (standard) or 8 (extended) hex digits", text);
  }
  std::uint32_t id = 0;
  for (char c : id_text) {
    const int v = hex_value(c);
    if (v < 0) return fail("identifier is not hexadecimal", text);
    id = id * 16 + static_cast<std::uint32_t>(v);
  }
  CanFrame f;
  if (id_text.size() == 3) {
    if (id > kStandardIdMask) return fail("standard identifier over 7FF", text);
    f.id = id;
  } else if (id & CAN_ERR_FLAG) {
    f.error = true;
    f.id = id & CAN_ERR_MASK;
  } else {
    if (id > kExtendedIdMask) return fail("extended identifier over 1FFFFFFF", text);
    f.id = id;
    f.extended = true;
  }
  std::string_view rest = text.substr(hash + 1);
  if (!rest.empty() && rest[0] == '#') {  // CAN FD
    if (f.error) return fail("an error frame cannot be CAN FD", text);
    if (rest.size() < 2) return fail("CAN FD frame needs a flags digit after '##'", text);
    const int flags = hex_value(rest[1]);
    if (flags < 0 || (flags & ~(CANFD_BRS | CANFD_ESI | CANFD_FDF)) != 0) {
      return fail("CAN FD flags digit must be 0-7", text);
    }
    f.fd = true;
    f.brs = (flags & CANFD_BRS) != 0;
    f.esi = (flags & CANFD_ESI) != 0;
    if (std::string e = parse_data(rest.substr(2), kFdMaxLen, f); !e.empty()) return fail(e, text);
    if (!valid_fd_length(f.len)) {
      return fail("CAN FD length " + std::to_string(f.len) + " is not a valid FD length", text);
    }
    return {f, {}};
  }
  if (!rest.empty() && (rest[0] == 'R' || rest[0] == 'r')) {
    if (f.error) return fail("an error frame cannot be a remote frame", text);
    f.remote = true;
    if (rest.size() == 2) {
      const int len = hex_value(rest[1]);
      if (len < 0 || len > 8) return fail("remote frame length must be 0-8", text);
      f.len = static_cast<std::uint8_t>(len);
    } else if (rest.size() > 2) {
      return fail("unexpected text after remote frame length", text);
    }
    return {f, {}};
  }
  if (rest.find('_') != std::string_view::npos) {
    return fail("classic frames with a DLC over 8 (len8_dlc '_') are not used by stance", text);
  }
  if (std::string e = parse_data(rest, kClassicMaxLen, f); !e.empty()) return fail(e, text);
  if (f.error && f.len != CAN_ERR_DLC) return fail("an error frame carries 8 data bytes", text);
  return {f, {}};
}

CandumpLine parse_candump_line(std::string_view line) {
  CandumpLine out;
  while (!line.empty() && (line.back() == '\n' || line.back() == '\r' || line.back() == ' ')) {
    line.remove_suffix(1);
  }
  std::size_t start = line.find_first_not_of(' ');
  if (start == std::string_view::npos || line[start] == '#') return out;
  line = line.substr(start);
  if (line[0] != '(') {
    out.error = "candump -L line must start with '(seconds.micros)': '" + std::string(line) + "'";
    return out;
  }
  const std::size_t close = line.find(')');
  if (close == std::string_view::npos) {
    out.error = "no ')' after the timestamp: '" + std::string(line) + "'";
    return out;
  }
  const std::string_view stamp = line.substr(1, close - 1);
  const std::size_t dot = stamp.find('.');
  if (dot == std::string_view::npos || dot == 0 || stamp.size() - dot - 1 != 6) {
    out.error = "timestamp must be seconds.microseconds (6 digits): '" + std::string(stamp) + "'";
    return out;
  }
  std::int64_t seconds = 0, micros = 0;
  for (std::size_t i = 0; i < stamp.size(); ++i) {
    if (i == dot) continue;
    const char c = stamp[i];
    if (c < '0' || c > '9') {
      out.error = "timestamp is not decimal: '" + std::string(stamp) + "'";
      return out;
    }
    (i < dot ? seconds : micros) = (i < dot ? seconds : micros) * 10 + (c - '0');
  }
  std::string_view rest = line.substr(close + 1);
  const std::size_t iface_start = rest.find_first_not_of(' ');
  if (iface_start == std::string_view::npos) {
    out.error = "no interface and frame after the timestamp";
    return out;
  }
  rest = rest.substr(iface_start);
  const std::size_t space = rest.find(' ');
  if (space == std::string_view::npos) {
    out.error = "no frame after the interface name: '" + std::string(line) + "'";
    return out;
  }
  out.interface = std::string(rest.substr(0, space));
  std::string_view frame_text = rest.substr(space + 1);
  // candump -L may append " R"/" T" (-x direction) after the frame: ignore a trailing word.
  if (const std::size_t sp = frame_text.find(' '); sp != std::string_view::npos) {
    frame_text = frame_text.substr(0, sp);
  }
  ParsedFrame p = parse_compact_frame(frame_text);
  if (!p.frame) {
    out.error = p.error;
    return out;
  }
  p.frame->timestamp = seconds * kNanosPerSecond + micros * 1000;
  out.frame = p.frame;
  return out;
}

std::string to_compact(const CanFrame& f) {
  char buf[16];
  std::string s;
  if (f.error) {
    std::snprintf(buf, sizeof buf, "%08X", static_cast<unsigned>(f.id | CAN_ERR_FLAG));
  } else if (f.extended) {
    std::snprintf(buf, sizeof buf, "%08X", static_cast<unsigned>(f.id));
  } else {
    std::snprintf(buf, sizeof buf, "%03X", static_cast<unsigned>(f.id));
  }
  s += buf;
  if (f.fd) {
    s += "##";
    s += "0123456789ABCDEF"[(f.brs ? CANFD_BRS : 0) | (f.esi ? CANFD_ESI : 0)];
  } else {
    s += '#';
    if (f.remote) {
      s += 'R';
      if (f.len > 0) s += static_cast<char>('0' + f.len);
      return s;
    }
  }
  for (std::size_t i = 0; i < f.len; ++i) {
    std::snprintf(buf, sizeof buf, "%02X", f.data[i]);
    s += buf;
  }
  return s;
}

CanFrame frame_from_compact(std::string_view text) {
  ParsedFrame p = parse_compact_frame(text);
  if (!p.frame) throw std::invalid_argument(p.error);
  return *p.frame;
}

}  // namespace stance::can
