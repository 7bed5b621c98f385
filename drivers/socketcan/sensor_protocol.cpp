#include "drivers/socketcan/sensor_protocol.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "drivers/socketcan/crc8.hpp"

namespace stance::can::sensor {

namespace {

constexpr std::int32_t kAngleLimitCounts = 31416;  // pi rad at 1e-4 rad

std::uint8_t frame_crc(std::uint32_t cob_id, const CanFrame& f) {
  std::array<std::uint8_t, 9> bytes{static_cast<std::uint8_t>(cob_id & 0xFF),
                                    static_cast<std::uint8_t>(cob_id >> 8)};
  for (std::size_t i = 0; i < 7; ++i) bytes[2 + i] = f.data[i];
  return crc8_h2f(bytes);
}

int group_of(int index) { return index < 4 ? 0 : (index < 6 ? 1 : 2); }
std::uint32_t group_mask(int group) {
  return group == 0 ? 0x00Fu : (group == 1 ? 0x030u : 0xFC0u);
}

}  // namespace

std::int16_t to_counts(double value, double scale) {
  if (!std::isfinite(value)) return kOverRangeHigh;
  const double c = std::round(value / scale);
  if (c >= kOverRangeHigh) return kOverRangeHigh;
  if (c <= kOverRangeLow) return kOverRangeLow;
  return static_cast<std::int16_t>(c);
}

CanFrame encode_sensor_frame(const NetworkLayout& l, const SensorFrame& s) {
  if (s.index < 0 || s.index >= kFramesPerSample || s.sequence < 0 || s.sequence > 15) {
    throw std::invalid_argument("sensor frame: index must be 0-11 and sequence 0-15");
  }
  const std::uint32_t cob = canopen::cob::tpdo1 + l.sensors;
  CanFrame f = classic_frame(cob, {0, 0, 0, 0, 0, 0, 0, 0});
  f.data[0] = static_cast<std::uint8_t>(s.index | (s.sequence << 4));
  for (std::size_t i = 0; i < 3; ++i) put_i16(f, 1 + 2 * i, s.value[i]);
  f.data[7] = frame_crc(cob, f);
  return f;
}

Decoded<SensorFrame> decode_sensor_frame(const NetworkLayout& l, const CanFrame& f) {
  using R = Decoded<SensorFrame>;
  const std::uint32_t cob = canopen::cob::tpdo1 + l.sensors;
  if (f.id != cob || f.extended) return R::reject("sensor TPDO1: wrong COB-ID");
  if (std::string p = canopen::classic_shape_problem(f, 8, "sensor TPDO1"); !p.empty()) {
    return R::reject(p);
  }
  const std::uint8_t crc = frame_crc(cob, f);
  if (crc != f.data[7]) {
    return R::reject("sensor TPDO1: CRC " + hex(f.data[7]) + " does not match " + hex(crc));
  }
  SensorFrame s;
  s.index = f.data[0] & 0x0F;
  s.sequence = f.data[0] >> 4;
  if (s.index >= kFramesPerSample) {
    return R::reject("sensor TPDO1: unknown index " + std::to_string(s.index));
  }
  for (std::size_t i = 0; i < 3; ++i) {
    s.value[i] = get_i16(f, 1 + 2 * i);
    if (s.value[i] == kOverRangeHigh || s.value[i] == kOverRangeLow) {
      return R::reject("sensor TPDO1: index " + std::to_string(s.index) + " value " +
                       std::to_string(i) + " is over range");
    }
    if (s.index >= 6 && s.index <= 8 && std::abs(s.value[i]) > kAngleLimitCounts) {
      return R::reject("sensor TPDO1: joint angle " + std::to_string((s.index - 6) * 3 + i) +
                       " of " + std::to_string(s.value[i] * kAngleScale) + " rad beyond +-pi");
    }
  }
  return R::ok(s);
}

std::array<CanFrame, kFramesPerSample> encode_sample(const NetworkLayout& l, int sequence,
                                                     const ForcePlateSample& plates,
                                                     const WalkerSample& walker,
                                                     const JointSample& joints) {
  std::array<SensorFrame, kFramesPerSample> s{};
  const auto force = [](const Wrench& w) {
    return std::array<std::int16_t, 3>{to_counts(w.fx, kForceScale), to_counts(w.fy, kForceScale),
                                       to_counts(w.fz, kForceScale)};
  };
  const auto moment = [](const Wrench& w) {
    return std::array<std::int16_t, 3>{to_counts(w.mx, kMomentScale),
                                       to_counts(w.my, kMomentScale),
                                       to_counts(w.mz, kMomentScale)};
  };
  const auto vec = [](Vec3 v) {
    return std::array<std::int16_t, 3>{to_counts(v.x, kForceScale), to_counts(v.y, kForceScale),
                                       to_counts(v.z, kForceScale)};
  };
  s[0].value = force(plates.left.wrench);
  s[1].value = moment(plates.left.wrench);
  s[2].value = force(plates.right.wrench);
  s[3].value = moment(plates.right.wrench);
  s[4].value = vec(walker.left);
  s[5].value = vec(walker.right);
  for (std::size_t j = 0; j < kJointCount; ++j) {
    s[6 + j / 3].value[j % 3] = to_counts(joints.angle[j], kAngleScale);
    s[9 + j / 3].value[j % 3] = to_counts(joints.velocity[j], kVelocityScale);
  }
  std::array<CanFrame, kFramesPerSample> frames{};
  for (int i = 0; i < kFramesPerSample; ++i) {
    s[static_cast<std::size_t>(i)].index = i;
    s[static_cast<std::size_t>(i)].sequence = sequence & 0x0F;
    frames[static_cast<std::size_t>(i)] = encode_sensor_frame(l, s[static_cast<std::size_t>(i)]);
  }
  return frames;
}

SampleAssembler::Completed SampleAssembler::add(const SensorFrame& s, Nanos received_at) {
  const int group = group_of(s.index);
  Pending& p = pending_[static_cast<std::size_t>(group)];
  if (p.sequence != s.sequence) {
    if (p.have != 0) ++torn_;
    p = Pending{};
    p.sequence = s.sequence;
  }
  p.have |= 1u << s.index;
  p.values[static_cast<std::size_t>(s.index)] = s.value;
  if ((p.have & group_mask(group)) != group_mask(group)) return Completed::none;
  return finish(group, received_at);
}

SampleAssembler::Completed SampleAssembler::finish(int group, Nanos t) {
  Pending& p = pending_[static_cast<std::size_t>(group)];
  const auto& v = p.values;
  const auto wrench = [&v](std::size_t f, std::size_t m) {
    return Wrench{v[f][0] * kForceScale,  v[f][1] * kForceScale,  v[f][2] * kForceScale,
                  v[m][0] * kMomentScale, v[m][1] * kMomentScale, v[m][2] * kMomentScale};
  };
  const auto vec = [&v](std::size_t f) {
    return Vec3{v[f][0] * kForceScale, v[f][1] * kForceScale, v[f][2] * kForceScale};
  };
  Completed done = Completed::none;
  if (group == 0) {
    const std::uint32_t seq = plates_.left.sequence + 1;
    plates_.left = {wrench(0, 1), t, seq};
    plates_.right = {wrench(2, 3), t, seq};
    done = Completed::plates;
  } else if (group == 1) {
    walker_.left = vec(4);
    walker_.right = vec(5);
    walker_.stamp = t;
    ++walker_.sequence;
    done = Completed::walker;
  } else {
    for (std::size_t j = 0; j < kJointCount; ++j) {
      joints_.angle[j] = v[6 + j / 3][j % 3] * kAngleScale;
      joints_.velocity[j] = v[9 + j / 3][j % 3] * kVelocityScale;
    }
    joints_.stamp = t;
    ++joints_.sequence;
    done = Completed::joints;
  }
  p = Pending{};  // a repeated frame of this sequence starts a new (torn) sample
  return done;
}

}  // namespace stance::can::sensor
