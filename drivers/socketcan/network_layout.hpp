#pragma once
// Who is on stance's CAN bus and with which parameters (docs/can_protocol.md): node ids, the
// stimulator's channel count and limits, heartbeat and keep-alive times. The controller's
// drivers, the device simulators and stance-candecode all read the same layout, so what one
// sends the others decode.
#include <array>
#include <cstdint>
#include <string>

#include "config/profile.hpp"
#include "core/pull.hpp"
#include "drivers/socketcan/canopen.hpp"

namespace stance::can {

struct NetworkLayout {
  canopen::NodeId controller = 0x01;  // NMT master, SYNC producer
  canopen::NodeId estop = 0x08;
  canopen::NodeId stimulator = 0x10;
  // One CiA 402 drive per pull direction, in core/pull.hpp's PullDirection order (FO, BA,
  // RI, LE): seed 001 §2.6.2's four actuators, front, back, right and left of the subject.
  std::array<canopen::NodeId, 4> actuators{0x21, 0x22, 0x23, 0x24};
  canopen::NodeId sensors = 0x30;

  int stim_channels = 0;           // channel numbers 1..stim_channels
  int stim_pw_max_us = 250;        // the stimulator's hardware maximum (<= 255: uint8 field)
  double stim_amplitude_max_ma = 100.0;  // <= 102.3 (10-bit field in 0.1 mA)

  Nanos heartbeat_period = from_ms(100);  // every producer
  Nanos heartbeat_timeout = from_ms(300); // every consumer: 3 periods
  // The stimulator's keep-alive: controller silent (no heartbeat for heartbeat_timeout, or
  // no command for command_timeout) -> hold the keep-alive baseline for keepalive_hold, then
  // ramp it down to zero over keepalive_ramp.
  Nanos command_timeout = from_ms(100);
  Nanos keepalive_hold = from_seconds(5.0);
  Nanos keepalive_ramp = from_seconds(3.0);
  Nanos estop_period = from_ms(50);        // e-stop state PDO, also sent on every change
  Nanos estop_timeout = from_ms(150);      // no valid e-stop state for this long = link lost
  Nanos controller_state_period = from_ms(100);
  Nanos baseline_period = from_ms(100);    // keep-alive baseline PDO, at most this often
  Nanos sdo_timeout = from_ms(100);

  double actuator_rated_force_n = 100.0;   // object 0x6076 of each drive, in N
  std::int16_t actuator_max_permille = 3000;

  canopen::NodeId actuator_for(PullDirection d) const {
    return actuators[static_cast<std::size_t>(d)];
  }
};

// The layout for a subject profile: the stimulator's channels are the highest channel number
// the profile uses, its limits the site's hardware limits. Throws std::invalid_argument
// naming the limit the protocol cannot carry (PW over 255 us, amplitude over 102.3 mA, more
// than 48 channels).
NetworkLayout layout_for(const config::Profile& profile);

// Empty when the layout is usable; otherwise what is wrong (duplicate node ids, timeouts not
// longer than their periods, fields out of range).
std::string layout_problem(const NetworkLayout& layout);

}  // namespace stance::can
