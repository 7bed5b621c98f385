#include "random_inputs.hpp"

#include <cmath>
#include <limits>

namespace stance::safety::testing {

namespace {
constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
}  // namespace

double RandomInputs::corrupt(double v, Faults::Sensor mode) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  switch (mode) {
    case Faults::Sensor::nan: return kNan;
    case Faults::Sensor::huge: return u(rng_) < 0 ? -1e12 : 1e12;
    case Faults::Sensor::negative: return -std::fabs(v) - 1e4;
    case Faults::Sensor::noise: return v + 500.0 * u(rng_);
    default: return v;
  }
}

void RandomInputs::randomise(const Sensors& s) {
  std::uniform_int_distribution<int> pick(0, 99);
  stuck_plates_ = s.plates;
  stuck_walker_ = s.walker;
  stuck_joints_ = s.joints;
  if (pick(rng_) < 50) {
    faults_ = Faults{};
    return;
  }
  const auto sensor = [&] {
    const int k = pick(rng_);
    return k < 70 ? Faults::Sensor::healthy : static_cast<Faults::Sensor>(1 + k % 6);
  };
  faults_.plate_left = sensor();
  faults_.plate_right = sensor();
  faults_.walker = sensor();
  faults_.joints = sensor();
  faults_.readback_wrong = pick(rng_) < 8;
  faults_.channel_error = pick(rng_) < 5;
  faults_.device_error = pick(rng_) < 3;
  faults_.status_stale = pick(rng_) < 5;
  faults_.estop_input = pick(rng_) < 4;
  faults_.overrun = pick(rng_) < 5;
  faults_.watchdog = pick(rng_) < 3;
  const int r = pick(rng_);
  faults_.request = r < 60 ? Faults::Request::fine : static_cast<Faults::Request>(1 + r % 5);
}

std::optional<states::Command> RandomInputs::command() {
  const int k = std::uniform_int_distribution<int>(0, 999)(rng_);
  if (k >= 40) return std::nullopt;
  static const char* kLines[] = {"stand", "stand", "stand", "sit", "lean forward",
                                 "lean forward-right", "lean nowhere", "erect", "pull FO 3",
                                 "pull BA 2", "pull FO 3", "pull LE 2", "pull BA 2", "pull RI 50", "feedback on", "feedback off",
                                 "ack", "ack", "ack", "estop"};
  return states::parse_command(kLines[k % (sizeof kLines / sizeof *kLines)]).command;
}

void RandomInputs::sample(Sensors& s, Nanos now, bool standing) {
  const ForcePlateSample old_plates = s.plates;
  const WalkerSample old_walker = s.walker;
  const JointSample old_joints = s.joints;
  s.sample(now, standing);
  const auto plate = [&](PlateSample& p, const PlateSample& old, const PlateSample& stuck,
                         Faults::Sensor mode) {
    if (mode == Faults::Sensor::off) {
      p = old;
    } else if (mode == Faults::Sensor::stuck) {
      p.wrench = stuck.wrench;
    } else {
      p.wrench.fz = corrupt(p.wrench.fz, mode);
      p.wrench.my = corrupt(p.wrench.my, mode);
    }
  };
  plate(s.plates.left, old_plates.left, stuck_plates_.left, faults_.plate_left);
  plate(s.plates.right, old_plates.right, stuck_plates_.right, faults_.plate_right);
  if (faults_.walker == Faults::Sensor::off) s.walker = old_walker;
  else if (faults_.walker == Faults::Sensor::stuck) s.walker.left = stuck_walker_.left;
  else s.walker.right.z = corrupt(s.walker.right.z, faults_.walker);
  if (faults_.joints == Faults::Sensor::off) {
    s.joints = old_joints;
  } else if (faults_.joints == Faults::Sensor::stuck) {
    s.joints.angle = stuck_joints_.angle;
    s.joints.velocity = stuck_joints_.velocity;
  } else {
    s.joints.angle[3] = corrupt(s.joints.angle[3], faults_.joints);
  }
  if (!faults_.status_stale) status_stamp_ = now;
  s.stim.stamp = status_stamp_;
  s.stim.device_error = faults_.device_error;
  for (ChannelStatus& c : s.stim.channels) c.state = ChannelState::ok;
  if (faults_.channel_error) s.stim.channels[0].state = ChannelState::electrode_error;
}

void RandomInputs::corrupt(std::vector<double>& request) {
  std::uniform_real_distribution<double> u(-1000.0, 1000.0);
  for (double& pw : request) {
    switch (faults_.request) {
      case Faults::Request::nan: pw = kNan; break;
      case Faults::Request::inf: pw = u(rng_) < 0 ? -kInf : kInf; break;
      case Faults::Request::huge: pw = 1e300; break;
      case Faults::Request::negative: pw = -1e9; break;
      case Faults::Request::random: pw = u(rng_); break;
      case Faults::Request::fine: break;
    }
  }
}

void RandomInputs::after_apply(Sensors& s) const {
  if (faults_.readback_wrong) s.stim.channels.back().applied_pw_us += 7;
}

}  // namespace stance::safety::testing
