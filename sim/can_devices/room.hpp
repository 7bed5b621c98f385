#pragma once
// The people in the room that the two-plane model cannot be (as app/sim_session.cpp plays them
// in-process): staff help the subject up when the sit-to-stand ramp starts and back into the
// chair when stimulation ramps down to zero, and the subject follows the display's target. Over
// CAN they learn all of it from the controller-state PDO (controller_state.hpp).
#include "drivers/socketcan/can_endpoint.hpp"
#include "drivers/socketcan/controller_state.hpp"
#include "sim/world.hpp"

namespace stance::sim::can_devices {

class Room {
 public:
  Room(can::CanEndpoint& endpoint, const can::NetworkLayout& layout, Subject& world);
  std::uint64_t rises() const { return rises_; }
  std::uint64_t sits() const { return sits_; }

 private:
  void on_state(const can::CanFrame& f);

  can::CanEndpoint& endpoint_;
  can::NetworkLayout layout_;
  Subject& world_;
  bool seen_ = false;
  can::ControllerState last_{};
  std::uint64_t rises_ = 0;
  std::uint64_t sits_ = 0;
};

}  // namespace stance::sim::can_devices
