#pragma once
// An SdoClient wired to the controller's endpoint: responses from 0x580 + node feed it, its
// requests go out as soon as the previous one completed. Drivers use transfer() while they
// configure and activate (waiting, with a timeout) and enqueue() + take_outcomes() during
// operation (never waiting in the control tick).
#include <vector>

#include "drivers/socketcan/can_master.hpp"
#include "drivers/socketcan/sdo_client.hpp"

namespace stance::can {

class SdoChannel {
 public:
  SdoChannel(CanMaster& master, canopen::NodeId server);
  SdoChannel(const SdoChannel&) = delete;
  SdoChannel& operator=(const SdoChannel&) = delete;

  void enqueue(canopen::SdoTransfer t);
  void clear_queue() { client_.clear_queue(); }
  bool idle() const { return client_.idle(); }
  // Sends what can be sent and checks the timeout; call after CanMaster::service().
  void pump();
  // Outcomes completed since the last call.
  std::vector<canopen::SdoOutcome> take_outcomes();

  // Waits for this one transfer (queued behind any others); an outcome with ok == false and
  // the reason on abort, timeout or a mismatched answer.
  canopen::SdoOutcome transfer(canopen::SdoTransfer t);
  // Convenience: expedited write / read, ok or the reason in `error`.
  bool write(std::uint16_t index, std::uint8_t sub, std::uint32_t value, std::uint8_t size,
             const std::string& purpose, std::string& error);
  bool read(std::uint16_t index, std::uint8_t sub, std::uint32_t& value,
            const std::string& purpose, std::string& error);

 private:
  CanMaster& master_;
  canopen::SdoClient client_;
  std::vector<canopen::SdoOutcome> outcomes_;
  std::uint64_t next_tag_ = 1;
};

}  // namespace stance::can
