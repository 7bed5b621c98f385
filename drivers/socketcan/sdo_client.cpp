#include "drivers/socketcan/sdo_client.hpp"

#include <stdexcept>

namespace stance::can::canopen {

SdoClient::SdoClient(NodeId server, Nanos timeout) : server_(server), timeout_(timeout) {
  if (!valid_node(server)) throw std::invalid_argument("SDO client: node id must be 1-127");
  if (timeout <= 0) throw std::invalid_argument("SDO client: timeout must be positive");
}

void SdoClient::enqueue(SdoTransfer t) {
  if (t.write && (t.size < 1 || t.size > 4)) {
    throw std::invalid_argument("SDO client: expedited write of " + std::to_string(t.size) +
                                " bytes (1-4 allowed)");
  }
  queue_.push_back(std::move(t));
}

std::optional<CanFrame> SdoClient::next_frame(Nanos now) {
  if (in_flight_ || queue_.empty()) return std::nullopt;
  in_flight_ = std::move(queue_.front());
  queue_.pop_front();
  sent_at_ = now;
  const SdoTransfer& t = *in_flight_;
  return t.write ? encode_sdo_download(server_, t.address, t.value, t.size)
                 : encode_sdo_upload_request(server_, t.address);
}

std::optional<SdoOutcome> SdoClient::on_response(const CanFrame& f, std::string& error) {
  const Decoded<SdoResponse> r = decode_sdo_response(f, server_);
  if (!r) {
    error = r.error;
    return std::nullopt;
  }
  if (!in_flight_) {
    error = "SDO response from node " + hex(server_) + " to no request";
    return std::nullopt;
  }
  SdoOutcome out;
  out.transfer = std::move(*in_flight_);
  in_flight_.reset();
  const std::string what = out.transfer.purpose + " (" + hex(out.transfer.address.index, 4) +
                           ":" + hex(out.transfer.address.sub) + ")";
  if (r->kind == SdoResponse::Kind::abort) {
    out.abort_code = r->value;
    out.error = what + " aborted by node " + hex(server_) + ": " +
                hex(r->value, 8) + " " + std::string(sdo_abort_text(r->value));
    return out;
  }
  if (!(r->address == out.transfer.address)) {
    out.error = what + ": response names " + hex(r->address.index, 4) + ":" +
                hex(r->address.sub);
    return out;
  }
  const bool write_done = r->kind == SdoResponse::Kind::download_done;
  if (write_done != out.transfer.write) {
    out.error = what + ": " + (write_done ? "download confirmation to a read"
                                          : "upload data in answer to a write");
    return out;
  }
  out.ok = true;
  out.value = r->value;
  out.size = r->size;
  return out;
}

std::optional<SdoOutcome> SdoClient::check_timeout(Nanos now) {
  if (!in_flight_ || now - sent_at_ <= timeout_) return std::nullopt;
  SdoOutcome out;
  out.transfer = std::move(*in_flight_);
  in_flight_.reset();
  out.abort_code = sdo_abort::timeout;
  out.error = out.transfer.purpose + " (" + hex(out.transfer.address.index, 4) + ":" +
              hex(out.transfer.address.sub) + "): no response from node " +
              hex(server_) + " within " + std::to_string(timeout_ / 1'000'000) + " ms";
  return out;
}

std::optional<SdoOutcome> SdoClient::fail_in_flight(std::string why) {
  if (!in_flight_) return std::nullopt;
  SdoOutcome out;
  out.transfer = std::move(*in_flight_);
  in_flight_.reset();
  out.error = out.transfer.purpose + ": " + std::move(why);
  return out;
}

}  // namespace stance::can::canopen
