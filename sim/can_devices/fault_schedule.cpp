#include "sim/can_devices/fault_schedule.hpp"

#include <linux/can/error.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "drivers/socketcan/candump_format.hpp"

namespace stance::sim::can_devices {

namespace {

const std::vector<std::string>& kinds() {
  static const std::vector<std::string> k{
      "stim-heartbeat-stop", "stim-silent", "electrode-error", "drive-fault", "drive-quick-stop",
      "sensor-silent", "estop-press", "estop-release", "estop-silent", "garbage",
      "error-passive", "bus-off", "restart"};
  return k;
}

PullDirection direction_of(const std::string& s, const std::string& spec) {
  if (const auto d = parse_pull_direction(s)) return *d;
  throw std::invalid_argument("fault '" + spec + "': direction must be FO, BA, RI or LE, got '" + s + "'");
}

can::CanFrame error_frame(std::uint32_t cls, std::uint8_t crtl) {
  can::CanFrame e;
  e.error = true;
  e.id = cls;
  e.len = 8;
  e.data[1] = crtl;
  return e;
}

}  // namespace

TimedFault parse_fault(const std::string& spec) {
  const std::size_t at = spec.find('@');
  if (at == std::string::npos || at == 0) {
    throw std::invalid_argument("fault '" + spec + "': expected KIND@SECONDS[:ARG]");
  }
  TimedFault f;
  f.text = spec;
  f.kind = spec.substr(0, at);
  if (std::find(kinds().begin(), kinds().end(), f.kind) == kinds().end()) {
    throw std::invalid_argument("fault '" + spec + "': unknown kind '" + f.kind + "'");
  }
  std::string rest = spec.substr(at + 1);
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    const std::size_t colon = rest.find(':', start);
    parts.push_back(rest.substr(start, colon - start));
    if (colon == std::string::npos) break;
    start = colon + 1;
  }
  double seconds = 0.0;
  try {
    std::size_t used = 0;
    seconds = std::stod(parts[0], &used);
    if (used != parts[0].size()) throw std::invalid_argument("trailing");
  } catch (const std::exception&) {
    throw std::invalid_argument("fault '" + spec + "': time '" + parts[0] + "' is not a number of seconds");
  }
  if (!std::isfinite(seconds) || seconds < 0.0) {
    throw std::invalid_argument("fault '" + spec + "': time must be >= 0 s");
  }
  f.at = from_seconds(seconds);
  if (parts.size() > 1) f.arg1 = parts[1];
  if (parts.size() > 2) f.arg2 = parts[2];
  if (parts.size() > 3) throw std::invalid_argument("fault '" + spec + "': too many ':' arguments");
  const bool needs_arg = f.kind == "electrode-error" || f.kind == "drive-fault" || f.kind == "drive-quick-stop";
  if (needs_arg && f.arg1.empty()) {
    throw std::invalid_argument("fault '" + spec + "': " + f.kind + " needs an argument after ':'");
  }
  if (f.kind == "electrode-error") {
    const int ch = std::atoi(f.arg1.c_str());
    if (ch < 1 || ch > 48) throw std::invalid_argument("fault '" + spec + "': channel must be 1-48");
  }
  if (f.kind == "drive-fault" || f.kind == "drive-quick-stop") direction_of(f.arg1, spec);
  return f;
}

FaultSchedule::FaultSchedule(std::vector<TimedFault> faults) : faults_(std::move(faults)) {
  std::stable_sort(faults_.begin(), faults_.end(),
                   [](const TimedFault& a, const TimedFault& b) { return a.at < b.at; });
}

std::vector<std::string> FaultSchedule::apply_due(Nanos now, DeviceSimulators& d, can::CanBus& bus) {
  std::vector<std::string> applied;
  while (next_ < faults_.size() && faults_[next_].at <= now) {
    const TimedFault& f = faults_[next_++];
    const std::string& k = f.kind;
    if (k == "stim-heartbeat-stop") {
      d.stimulator().set_heartbeat_enabled(false);
    } else if (k == "stim-silent") {
      d.stimulator().set_silent(true);
    } else if (k == "electrode-error") {
      d.stimulator().inject_channel_error(std::atoi(f.arg1.c_str()), ChannelState::electrode_error, now);
    } else if (k == "drive-fault") {
      const std::uint16_t code =
          f.arg2.empty() ? 0x2310 : static_cast<std::uint16_t>(std::stoul(f.arg2, nullptr, 16));
      d.drive(direction_of(f.arg1, f.text)).inject_fault(code, now);
    } else if (k == "drive-quick-stop") {
      d.drive(direction_of(f.arg1, f.text)).local_quick_stop(now);
    } else if (k == "sensor-silent") {
      d.sensors().set_silent(true);
    } else if (k == "estop-press") {
      d.estop().press(now);
    } else if (k == "estop-release") {
      d.estop().release(now);
    } else if (k == "estop-silent") {
      d.estop().set_silent(true);
    } else if (k == "garbage") {
      for (const char* g : {"123#DEADBEEF", "1B0#307B00D3FF250D26", "190#810F00000000000F",
                            "710#06", "7FF#", "5A1#6060600000000000"}) {
        bus.send(can::frame_from_compact(g));
      }
    } else if (k == "error-passive") {
      bus.send(error_frame(CAN_ERR_CRTL, CAN_ERR_CRTL_RX_PASSIVE | CAN_ERR_CRTL_TX_PASSIVE));
    } else if (k == "bus-off") {
      bus.send(error_frame(CAN_ERR_BUSOFF, 0));
    } else if (k == "restart") {
      bus.send(error_frame(CAN_ERR_RESTARTED, 0));
    }
    applied.push_back(f.text);
  }
  return applied;
}

}  // namespace stance::sim::can_devices
