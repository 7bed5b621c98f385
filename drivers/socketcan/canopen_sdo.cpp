#include "drivers/socketcan/canopen_sdo.hpp"

#include <string>

namespace stance::can::canopen {

std::string_view sdo_abort_text(std::uint32_t code) {
  switch (code) {
    case 0x05030000: return "toggle bit not alternated";
    case 0x05040000: return "SDO protocol timed out";
    case 0x05040001: return "client/server command specifier not valid or unknown";
    case 0x05040005: return "out of memory";
    case 0x06010000: return "unsupported access to an object";
    case 0x06010001: return "attempt to read a write only object";
    case 0x06010002: return "attempt to write a read only object";
    case 0x06020000: return "object does not exist in the object dictionary";
    case 0x06040041: return "object cannot be mapped to the PDO";
    case 0x06040043: return "general parameter incompatibility";
    case 0x06060000: return "access failed due to a hardware error";
    case 0x06070010: return "data type does not match, length of service parameter does not match";
    case 0x06070012: return "data type does not match, length of service parameter too high";
    case 0x06070013: return "data type does not match, length of service parameter too low";
    case 0x06090011: return "sub-index does not exist";
    case 0x06090030: return "invalid value for parameter (download only)";
    case 0x06090031: return "value of parameter written too high (download only)";
    case 0x06090032: return "value of parameter written too low (download only)";
    case 0x08000000: return "general error";
    case 0x08000020: return "data cannot be transferred or stored to the application";
    case 0x08000021: return "data cannot be transferred or stored because of local control";
    case 0x08000022: return "data cannot be transferred or stored because of the present device state";
    default: return "unknown abort code";
  }
}

namespace {

CanFrame sdo_frame(std::uint32_t cob_id, std::uint8_t cmd, SdoAddress a, std::uint32_t data) {
  CanFrame f = classic_frame(cob_id, {cmd, 0, 0, 0, 0, 0, 0, 0});
  put_u16(f, 1, a.index);
  f.data[3] = a.sub;
  put_u32(f, 4, data);
  return f;
}

std::uint32_t masked(std::uint32_t value, std::uint8_t size) {
  return size >= 4 ? value : value & ((1u << (8 * size)) - 1u);
}

// Common shape checks; fills the address.
std::string sdo_shape(const CanFrame& f, std::uint32_t expected_id, std::string_view what,
                      SdoAddress& a) {
  if (f.id != expected_id || f.extended) {
    return std::string(what) + ": COB-ID " + hex(f.id, 3) + " is not " + hex(expected_id, 3);
  }
  if (std::string p = classic_shape_problem(f, 8, what); !p.empty()) return p;
  a.index = get_u16(f, 1);
  a.sub = f.data[3];
  return {};
}

// Expedited size from the n bits, when the s bit is set; 4 when not given.
std::uint8_t expedited_size(std::uint8_t cmd) {
  if ((cmd & 0x01) == 0) return 4;
  return static_cast<std::uint8_t>(4 - ((cmd >> 2) & 0x03));
}

}  // namespace

CanFrame encode_sdo_download(NodeId server, SdoAddress a, std::uint32_t value, std::uint8_t size) {
  const std::uint8_t n = static_cast<std::uint8_t>(4 - size);
  return sdo_frame(cob::sdo_rx + server, static_cast<std::uint8_t>(0x23 | (n << 2)), a,
                   masked(value, size));
}

CanFrame encode_sdo_upload_request(NodeId server, SdoAddress a) {
  return sdo_frame(cob::sdo_rx + server, 0x40, a, 0);
}

CanFrame encode_sdo_download_done(NodeId server, SdoAddress a) {
  return sdo_frame(cob::sdo_tx + server, 0x60, a, 0);
}

CanFrame encode_sdo_upload_data(NodeId server, SdoAddress a, std::uint32_t value,
                                std::uint8_t size) {
  const std::uint8_t n = static_cast<std::uint8_t>(4 - size);
  return sdo_frame(cob::sdo_tx + server, static_cast<std::uint8_t>(0x43 | (n << 2)), a,
                   masked(value, size));
}

CanFrame encode_sdo_abort(NodeId server, SdoAddress a, std::uint32_t code, bool to_server) {
  return sdo_frame((to_server ? cob::sdo_rx : cob::sdo_tx) + server, 0x80, a, code);
}

Decoded<SdoRequest> decode_sdo_request(const CanFrame& f, NodeId server) {
  using R = Decoded<SdoRequest>;
  SdoRequest r;
  if (std::string p = sdo_shape(f, cob::sdo_rx + server, "SDO request", r.address); !p.empty()) {
    return R::reject(p);
  }
  const std::uint8_t cmd = f.data[0];
  const std::uint8_t ccs = cmd >> 5;
  if (cmd == 0x80) {
    r.kind = SdoRequest::Kind::abort;
    r.value = get_u32(f, 4);
    return R::ok(r);
  }
  if (ccs == 1) {  // initiate download
    if ((cmd & 0x02) == 0) {
      return R::reject("SDO request: segmented download to " + hex(r.address.index, 4) +
                       " (stance devices speak expedited SDO only)");
    }
    if ((cmd & 0x10) != 0) return R::reject("SDO request: reserved bit 4 set in " + hex(cmd));
    r.kind = SdoRequest::Kind::download;
    r.size = expedited_size(cmd);
    r.value = get_u32(f, 4);
    if (masked(r.value, r.size) != r.value) {
      return R::reject("SDO request: data beyond the " + std::to_string(r.size) +
                       " bytes the command specifier gives");
    }
    return R::ok(r);
  }
  if (ccs == 2) {  // initiate upload
    if ((cmd & 0x1F) != 0) return R::reject("SDO request: upload request with bits set: " + hex(cmd));
    r.kind = SdoRequest::Kind::upload;
    return R::ok(r);
  }
  return R::reject("SDO request: command specifier " + hex(cmd) +
                   " is not an expedited download, upload or abort");
}

Decoded<SdoResponse> decode_sdo_response(const CanFrame& f, NodeId server) {
  using R = Decoded<SdoResponse>;
  SdoResponse r;
  if (std::string p = sdo_shape(f, cob::sdo_tx + server, "SDO response", r.address); !p.empty()) {
    return R::reject(p);
  }
  const std::uint8_t cmd = f.data[0];
  if (cmd == 0x80) {
    r.kind = SdoResponse::Kind::abort;
    r.value = get_u32(f, 4);
    return R::ok(r);
  }
  if (cmd == 0x60) {
    if (get_u32(f, 4) != 0) return R::reject("SDO response: download confirmation with data");
    r.kind = SdoResponse::Kind::download_done;
    return R::ok(r);
  }
  if ((cmd >> 5) == 2) {  // initiate upload response
    if ((cmd & 0x02) == 0) {
      return R::reject("SDO response: segmented upload of " + hex(r.address.index, 4) +
                       " (expedited only)");
    }
    if ((cmd & 0x10) != 0) return R::reject("SDO response: reserved bit 4 set in " + hex(cmd));
    r.kind = SdoResponse::Kind::upload_data;
    r.size = expedited_size(cmd);
    r.value = get_u32(f, 4);
    if (masked(r.value, r.size) != r.value) {
      return R::reject("SDO response: data beyond the " + std::to_string(r.size) +
                       " bytes the command specifier gives");
    }
    return R::ok(r);
  }
  return R::reject("SDO response: command specifier " + hex(cmd) +
                   " is not a download confirmation, expedited upload or abort");
}

std::int32_t sdo_signed(std::uint32_t value, std::uint8_t size) {
  if (size >= 4) return static_cast<std::int32_t>(value);
  const std::uint32_t sign = 1u << (8 * size - 1);
  const std::uint32_t v = masked(value, size);
  return static_cast<std::int32_t>((v ^ sign)) - static_cast<std::int32_t>(sign);
}

}  // namespace stance::can::canopen
