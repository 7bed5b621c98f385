#pragma once
// stance's sensor node profile (docs/can_protocol.md, "Sensor node"): one sample of every
// sensor per SYNC as 12 multiplexed TPDO1 frames (0x180 + node), 8 bytes each:
//   byte 0: bits 0-3 index (table below), bits 4-7 sample sequence (mod 16)
//   bytes 1-6: three int16 (LE) values; byte 7: CRC-8/H2F over the COB-ID (2 bytes LE) and
//   bytes 0-6.
//   index 0/2: left/right plate force Fx Fy Fz, 0.1 N      1/3: moment Mx My Mz, 0.01 N*m
//   index 4/5: left/right walker handle Fx Fy Fz, 0.1 N
//   index 6-8: joint angles (core/sensors.hpp Joint order), 1e-4 rad
//   index 9-11: joint velocities, 1e-3 rad/s
// The values 0x7FFF and 0x8000 mean "over range"; the node sends them for anything it cannot
// represent and the decoder rejects them, as it rejects angles beyond +-pi, unknown indices,
// wrong lengths and CRC mismatches.
#include <array>
#include <cstdint>
#include <optional>

#include "core/sensors.hpp"
#include "drivers/socketcan/canopen.hpp"
#include "drivers/socketcan/network_layout.hpp"

namespace stance::can::sensor {

constexpr int kFramesPerSample = 12;
constexpr double kForceScale = 0.1;     // N per count
constexpr double kMomentScale = 0.01;   // N*m per count
constexpr double kAngleScale = 1e-4;    // rad per count
constexpr double kVelocityScale = 1e-3; // rad/s per count
constexpr std::int16_t kOverRangeHigh = 0x7FFF;
constexpr std::int16_t kOverRangeLow = -0x8000;

struct SensorFrame {
  int index = 0;     // 0..11
  int sequence = 0;  // 0..15
  std::array<std::int16_t, 3> value{};
};

// Counts for a physical value at `scale`: rounded, or the over-range code.
std::int16_t to_counts(double value, double scale);

CanFrame encode_sensor_frame(const NetworkLayout& l, const SensorFrame& s);
Decoded<SensorFrame> decode_sensor_frame(const NetworkLayout& l, const CanFrame& f);

// The 12 frames of one sample (sample stamps and sequences are the receiver's business).
std::array<CanFrame, kFramesPerSample> encode_sample(const NetworkLayout& l, int sequence,
                                                     const ForcePlateSample& plates,
                                                     const WalkerSample& walker,
                                                     const JointSample& joints);

// Reassembles samples from decoded frames. Each device's group (plates: 0-3, walker: 4-5,
// joints: 6-11) completes on its own, when all its frames of one sequence have arrived; a
// frame of a new sequence abandons an unfinished group (counted as torn).
class SampleAssembler {
 public:
  // Returns which group the frame completed, if any.
  enum class Completed : std::uint8_t { none, plates, walker, joints };
  Completed add(const SensorFrame& s, Nanos received_at);

  // The latest complete samples; their sequence numbers count completed samples from 1.
  const ForcePlateSample& plates() const { return plates_; }
  const WalkerSample& walker() const { return walker_; }
  const JointSample& joints() const { return joints_; }
  std::uint64_t torn() const { return torn_; }

 private:
  struct Pending {
    int sequence = -1;
    std::uint32_t have = 0;  // bit per index
    std::array<std::array<std::int16_t, 3>, kFramesPerSample> values{};
  };
  Completed finish(int group, Nanos t);

  std::array<Pending, 3> pending_{};
  ForcePlateSample plates_{};
  WalkerSample walker_{};
  JointSample joints_{};
  std::uint64_t torn_ = 0;
};

}  // namespace stance::can::sensor
