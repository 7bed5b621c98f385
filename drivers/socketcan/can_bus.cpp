#include "drivers/socketcan/can_bus.hpp"

namespace stance::can {

bool CanFilter::matches(const CanFrame& f) const {
  if (f.error || f.extended != extended) return false;
  return (f.id & mask) == (id & mask);
}

IoStatus CanBus::send(const CanFrame& f) {
  if (std::string problem = frame_problem(f); !problem.empty()) {
    ++counters_.tx_refused;
    return IoStatus::failure(std::string(name()) + ": not sent: " + problem);
  }
  if (f.fd && !fd_capable()) {
    ++counters_.tx_refused;
    return IoStatus::failure(std::string(name()) + ": not sent: CAN FD frame on a classic bus");
  }
  if (!f.error && state() == BusState::bus_off) {
    ++counters_.tx_refused;
    return IoStatus::failure(std::string(name()) + ": not sent: controller is bus-off");
  }
  IoStatus s = do_send(f);
  if (s) {
    ++counters_.tx_frames;
  } else {
    ++counters_.tx_refused;
  }
  return s;
}

std::optional<CanFrame> CanBus::receive() {
  std::optional<CanFrame> f = do_receive();
  if (!f) return f;
  if (f->error) {
    ++counters_.rx_error_frames;
    tracker_.on_error_frame(*f);
  } else {
    ++counters_.rx_frames;
  }
  return f;
}

}  // namespace stance::can
