#pragma once
// Per-channel stimulation values at the stimulator edge: PW is a whole number of µs and
// amplitude is in mA (design.md, "Frames, units, names").
#include <cstdint>
#include <string>
#include <vector>

#include "core/time.hpp"

namespace stance {

enum class ChannelState : std::uint8_t { ok, electrode_error, output_error, off };

struct ChannelStatus {
  int channel = 0;
  int applied_pw_us = 0;       // what the stimulator reports it delivered
  double applied_amplitude_ma = 0.0;
  ChannelState state = ChannelState::ok;
};

struct StimulatorStatus {
  std::vector<ChannelStatus> channels;  // one per configured channel, in profile order
  bool device_error = false;
  std::string device_error_reason;  // what the device or its driver says is wrong, if known
  // The link to the stimulator is lost (bus-off, its heartbeat or status missing): it may
  // still be stimulating with what it last got, or holding its own keep-alive baseline.
  bool link_lost = false;
  std::string link_lost_reason;
  // Which write the applied values answer, counted back from the newest write: 0 = the newest,
  // 1 = the one before, ... A device that echoes the sequence of the command it applied (the
  // CAN stimulator's TPDO2) says so; -1 = unknown (the check then accepts the newest or the
  // one before, one tick of latency).
  int readback_age = -1;
  // The stimulator is running its own keep-alive (holding its baseline or ramping it down):
  // the applied values answer no command, so they are not compared with one. link_lost or
  // device_error says why.
  bool self_holding = false;
  Nanos stamp = 0;
};

}  // namespace stance
