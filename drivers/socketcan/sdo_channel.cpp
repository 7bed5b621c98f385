#include "drivers/socketcan/sdo_channel.hpp"

namespace stance::can {

SdoChannel::SdoChannel(CanMaster& master, canopen::NodeId server)
    : master_(master), client_(server, master.layout().sdo_timeout) {
  master_.endpoint().on(canopen::cob::sdo_tx + server, [this](const CanFrame& f) {
    std::string error;
    if (std::optional<canopen::SdoOutcome> o = client_.on_response(f, error)) {
      outcomes_.push_back(std::move(*o));
    } else {
      master_.endpoint().reject(f, error);
    }
  });
}

void SdoChannel::enqueue(canopen::SdoTransfer t) {
  t.tag = next_tag_++;
  client_.enqueue(std::move(t));
}

void SdoChannel::pump() {
  const Nanos t = master_.now();
  if (std::optional<canopen::SdoOutcome> o = client_.check_timeout(t)) {
    outcomes_.push_back(std::move(*o));
  }
  if (std::optional<CanFrame> f = client_.next_frame(t)) {
    if (IoStatus s = master_.endpoint().send(*f); !s) {
      // Not sent: report it now rather than as a timeout later.
      if (std::optional<canopen::SdoOutcome> o = client_.fail_in_flight("not sent: " + s.error)) {
        outcomes_.push_back(std::move(*o));
      }
    }
  }
}

std::vector<canopen::SdoOutcome> SdoChannel::take_outcomes() {
  std::vector<canopen::SdoOutcome> out;
  out.swap(outcomes_);
  return out;
}

canopen::SdoOutcome SdoChannel::transfer(canopen::SdoTransfer t) {
  const std::string purpose = t.purpose;
  const std::uint64_t tag = next_tag_;
  enqueue(std::move(t));
  std::optional<canopen::SdoOutcome> mine;
  // Queued transfers ahead of this one each get their own timeout.
  const Nanos wait = master_.layout().sdo_timeout * static_cast<Nanos>(client_.queued() + 2);
  master_.await(
      [&] {
        pump();
        for (auto it = outcomes_.begin(); it != outcomes_.end(); ++it) {
          if (it->transfer.tag == tag) {
            mine = std::move(*it);
            outcomes_.erase(it);
            return true;
          }
        }
        return false;
      },
      wait);
  if (mine) return *mine;
  canopen::SdoOutcome fail;
  fail.error = purpose + ": no SDO outcome from node " + hex(client_.server());
  return fail;
}

bool SdoChannel::write(std::uint16_t index, std::uint8_t sub, std::uint32_t value,
                       std::uint8_t size, const std::string& purpose, std::string& error) {
  const canopen::SdoOutcome o = transfer({true, {index, sub}, value, size, purpose});
  if (!o.ok) error = o.error;
  return o.ok;
}

bool SdoChannel::read(std::uint16_t index, std::uint8_t sub, std::uint32_t& value,
                      const std::string& purpose, std::string& error) {
  const canopen::SdoOutcome o = transfer({false, {index, sub}, 0, 0, purpose});
  if (!o.ok) {
    error = o.error;
    return false;
  }
  value = o.value;
  return true;
}

}  // namespace stance::can
