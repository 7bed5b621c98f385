#include "drivers/socketcan/network_layout.hpp"

#include <algorithm>
#include <set>
#include <stdexcept>

namespace stance::can {

namespace {
constexpr int kMaxChannels = 48;  // 16 groups of 3 (4-bit group index)
constexpr double kMaxAmplitudeMa = 102.3;
}  // namespace

NetworkLayout layout_for(const config::Profile& profile) {
  NetworkLayout l;
  int highest = 0;
  double amplitude = 0.0;
  for (const config::Muscle& m : profile.muscles) {
    highest = std::max(highest, m.channel);
    amplitude = std::max(amplitude, m.amplitude_ma);
  }
  l.stim_channels = highest;
  l.stim_pw_max_us = profile.limits.hardware_pw_max_us;
  if (l.stim_pw_max_us > 255) {
    throw std::invalid_argument("CAN stimulator profile: hardware PW maximum " +
                                std::to_string(l.stim_pw_max_us) +
                                " us does not fit the 8-bit PW field (<= 255 us)");
  }
  if (amplitude > kMaxAmplitudeMa) {
    throw std::invalid_argument("CAN stimulator profile: amplitude " + std::to_string(amplitude) +
                                " mA does not fit the 10-bit 0.1 mA field (<= 102.3 mA)");
  }
  if (highest > kMaxChannels) {
    throw std::invalid_argument("CAN stimulator profile: channel " + std::to_string(highest) +
                                " over the 48 channels the command PDO can address");
  }
  if (std::string p = layout_problem(l); !p.empty()) throw std::invalid_argument(p);
  return l;
}

std::string layout_problem(const NetworkLayout& l) {
  std::set<unsigned> ids{l.controller, l.estop, l.stimulator, l.sensors};
  for (canopen::NodeId a : l.actuators) ids.insert(a);
  if (ids.size() != 8) return "CAN layout: two nodes share a node id";
  for (unsigned id : ids) {
    if (!canopen::valid_node(id)) return "CAN layout: node id " + std::to_string(id) + " not 1-127";
  }
  if (l.stim_channels < 1 || l.stim_channels > kMaxChannels) {
    return "CAN layout: stimulator channels must be 1-48, got " + std::to_string(l.stim_channels);
  }
  if (l.stim_pw_max_us < 1 || l.stim_pw_max_us > 255) return "CAN layout: PW maximum must be 1-255 us";
  if (!(l.stim_amplitude_max_ma > 0.0) || l.stim_amplitude_max_ma > kMaxAmplitudeMa) {
    return "CAN layout: amplitude maximum must be in (0, 102.3] mA";
  }
  if (l.heartbeat_period <= 0 || l.heartbeat_timeout <= l.heartbeat_period) {
    return "CAN layout: heartbeat timeout must be longer than the heartbeat period";
  }
  if (l.estop_period <= 0 || l.estop_timeout <= l.estop_period) {
    return "CAN layout: e-stop timeout must be longer than its period";
  }
  if (l.command_timeout <= 0 || l.keepalive_hold < 0 || l.keepalive_ramp <= 0) {
    return "CAN layout: keep-alive times must be positive (hold may be 0)";
  }
  if (l.sdo_timeout <= 0 || l.controller_state_period <= 0 || l.baseline_period <= 0) {
    return "CAN layout: SDO timeout and PDO periods must be positive";
  }
  if (!(l.actuator_rated_force_n > 0.0) || l.actuator_max_permille < 1) {
    return "CAN layout: actuator rated force and maximum must be positive";
  }
  return {};
}

}  // namespace stance::can
