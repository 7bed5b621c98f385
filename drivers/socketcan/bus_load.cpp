#include "drivers/socketcan/bus_load.hpp"

#include <cstdio>

#include "drivers/socketcan/sensor_protocol.hpp"
#include "drivers/socketcan/stim_protocol.hpp"

namespace stance::can {

BusLoad protocol_bus_load(const NetworkLayout& l, double rate_hz) {
  const double groups = stim::groups_for(l.stim_channels);
  const double hb_rate = 1.0 / to_seconds(l.heartbeat_period);
  BusLoad load;
  const auto add = [&load](std::string what, int bytes, double per_s) {
    const double bits = per_s * classic_frame_bits_worst_case(bytes);
    load.rows.push_back({std::move(what), bytes, per_s, bits});
    load.bits_per_s += bits;
  };
  add("SYNC (controller)", 1, rate_hz);
  add("sensor node TPDO1 x12", 8, sensor::kFramesPerSample * rate_hz);
  add("stimulator command RPDO1 x" + std::to_string(static_cast<int>(groups)), 8, groups * rate_hz);
  add("stimulator status TPDO1 x" + std::to_string(static_cast<int>(groups)), 8, groups * rate_hz);
  add("stimulator state TPDO2", 3, rate_hz);
  add("actuator status TPDO1 x4", 4, 4.0 * rate_hz);
  add("controller state TPDO1 (every tick: ramps)", 8, rate_hz);
  add("stimulator keep-alive baseline RPDO2", 8, groups / to_seconds(l.baseline_period));
  add("heartbeats x8 nodes", 1, 8.0 * hb_rate);
  add("e-stop state TPDO1", 3, 1.0 / to_seconds(l.estop_period));
  // A pull every 5 s (seed 001 §2.6.2): two RPDO1 and at most two SDO writes with answers.
  add("actuator RPDO1 + SDO (pulls, 5 s apart)", 8, 6.0 / 5.0);
  return load;
}

std::string bus_load_problem(const NetworkLayout& l, double rate_hz) {
  const BusLoad load = protocol_bus_load(l, rate_hz);
  const double f = load.fraction(kBitrate);
  if (f < kMaxLoadFraction) return {};
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "CAN bus load %.1f %% at 1 Mbit/s with %d stimulator channels at %.0f Hz is over "
                "the 50 %% limit: lower the control rate, or split sensors and stimulation onto "
                "two buses (CAN FD is not used by stance's profile)",
                100.0 * f, l.stim_channels, rate_hz);
  return buf;
}

std::string format_bus_load(const BusLoad& load, double bitrate) {
  std::string s = "| message | data bytes | frames/s | worst-case bits/frame | kbit/s |\n"
                  "|---|---|---|---|---|\n";
  char buf[256];
  for (const LoadRow& r : load.rows) {
    std::snprintf(buf, sizeof buf, "| %s | %d | %.1f | %d | %.1f |\n", r.message.c_str(), r.data_bytes,
                  r.frames_per_s, classic_frame_bits_worst_case(r.data_bytes), r.bits_per_s / 1000.0);
    s += buf;
  }
  std::snprintf(buf, sizeof buf, "| **total** | | | | **%.1f (%.1f %% of %.0f kbit/s)** |\n",
                load.bits_per_s / 1000.0, 100.0 * load.fraction(bitrate), bitrate / 1000.0);
  s += buf;
  return s;
}

}  // namespace stance::can
