#pragma once
// CANopen SDO (CiA 301 §7.2.4), expedited transfers only: up to 4 data bytes in one request
// and one response, which is all the CiA 402 objects stance touches need. Segmented and block
// transfers are rejected with that reason. Every SDO frame has 8 bytes:
//   byte 0 command specifier, bytes 1-2 index (LE), byte 3 sub-index, bytes 4-7 data / code.
// Requests (client -> server, 0x600 + node):
//   0x2F/0x2B/0x27/0x23  expedited download (write) of 1/2/3/4 bytes (0x22: size not given)
//   0x40                 upload (read) request
//   0x80                 abort
// Responses (server -> client, 0x580 + node):
//   0x60                 download confirmation
//   0x4F/0x4B/0x47/0x43  expedited upload response with 1/2/3/4 bytes (0x42: size not given)
//   0x80                 abort, with a CiA 301 abort code (table below)
#include <cstdint>
#include <string_view>

#include "drivers/socketcan/canopen.hpp"

namespace stance::can::canopen {

// CiA 301 §7.2.4.3.17, the abort codes stance's devices send or recognise.
namespace sdo_abort {
constexpr std::uint32_t toggle_bit = 0x05030000;
constexpr std::uint32_t timeout = 0x05040000;
constexpr std::uint32_t bad_command = 0x05040001;
constexpr std::uint32_t unsupported_access = 0x06010000;
constexpr std::uint32_t write_only = 0x06010001;
constexpr std::uint32_t read_only = 0x06010002;
constexpr std::uint32_t no_object = 0x06020000;
constexpr std::uint32_t length_mismatch = 0x06070010;
constexpr std::uint32_t no_sub_index = 0x06090011;
constexpr std::uint32_t invalid_value = 0x06090030;
constexpr std::uint32_t value_too_high = 0x06090031;
constexpr std::uint32_t value_too_low = 0x06090032;
constexpr std::uint32_t general = 0x08000000;
constexpr std::uint32_t device_state = 0x08000022;
}  // namespace sdo_abort
// The CiA 301 text of an abort code ("object does not exist in the object dictionary", ...);
// "unknown abort code" for codes outside the standard table.
std::string_view sdo_abort_text(std::uint32_t code);

struct SdoAddress {
  std::uint16_t index = 0;
  std::uint8_t sub = 0;
  friend bool operator==(SdoAddress, SdoAddress) = default;
};

struct SdoRequest {
  enum class Kind : std::uint8_t { download, upload, abort };
  Kind kind = Kind::upload;
  SdoAddress address;
  std::uint32_t value = 0;  // download: the data (LE); abort: the code
  std::uint8_t size = 0;    // download: 1..4 bytes
};

struct SdoResponse {
  enum class Kind : std::uint8_t { download_done, upload_data, abort };
  Kind kind = Kind::download_done;
  SdoAddress address;
  std::uint32_t value = 0;  // upload_data: the data; abort: the code
  std::uint8_t size = 0;    // upload_data: 1..4 bytes
};

CanFrame encode_sdo_download(NodeId server, SdoAddress a, std::uint32_t value, std::uint8_t size);
CanFrame encode_sdo_upload_request(NodeId server, SdoAddress a);
CanFrame encode_sdo_download_done(NodeId server, SdoAddress a);
CanFrame encode_sdo_upload_data(NodeId server, SdoAddress a, std::uint32_t value,
                                std::uint8_t size);
// Abort from either side: `to_server` selects 0x600 + node (client abort) or 0x580 + node.
CanFrame encode_sdo_abort(NodeId server, SdoAddress a, std::uint32_t code, bool to_server);

// Decodes a frame on 0x600 + `server` (what a device receives).
Decoded<SdoRequest> decode_sdo_request(const CanFrame& f, NodeId server);
// Decodes a frame on 0x580 + `server` (what the client receives).
Decoded<SdoResponse> decode_sdo_response(const CanFrame& f, NodeId server);

// Sign-extends an expedited value of `size` bytes.
std::int32_t sdo_signed(std::uint32_t value, std::uint8_t size);

}  // namespace stance::can::canopen
