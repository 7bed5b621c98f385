#include "sim/fault_injection/fault_spec.hpp"

#include <charconv>
#include <cmath>

#include <fmt/format.h>

namespace stance::sim::faults {

namespace {

struct DeviceName {
  TargetDevice device;
  std::string_view name;
};
constexpr DeviceName kDevices[] = {
    {TargetDevice::force_plate_left, "force_plate.left"},
    {TargetDevice::force_plate_right, "force_plate.right"},
    {TargetDevice::walker_left, "walker.left"},
    {TargetDevice::walker_right, "walker.right"},
    {TargetDevice::walker, "walker"},
    {TargetDevice::joint_sensors, "joint_sensors"},
    {TargetDevice::stimulator, "stimulator"},
    {TargetDevice::actuator, "actuator"},
    {TargetDevice::control_loop, "control_loop"},
    {TargetDevice::estop_input, "estop_input"},
    {TargetDevice::subject_engine, "subject_engine"},
};

struct ModeName {
  Mode mode;
  std::string_view name;
};
constexpr ModeName kModes[] = {
    {Mode::off, "off"},
    {Mode::stuck, "stuck"},
    {Mode::noise, "noise"},
    {Mode::drift, "drift"},
    {Mode::offset, "offset"},
    {Mode::nan, "nan"},
    {Mode::out_of_range, "out_of_range"},
    {Mode::delay, "delay"},
    {Mode::drop, "drop"},
    {Mode::channel_failure, "channel_failure"},
    {Mode::status_error, "status_error"},
    {Mode::readback_mismatch, "readback_mismatch"},
    {Mode::link_lost, "link_lost"},
    {Mode::fault, "fault"},
    {Mode::stuck_pulling, "stuck_pulling"},
    {Mode::stall, "stall"},
    {Mode::press, "press"},
};

const std::vector<std::string_view> kPlateAxes = {"fx", "fy", "fz", "mx", "my", "mz"};
const std::vector<std::string_view> kHandleAxes = {"x", "y", "z"};
// core/sensors.hpp's Joint order.
const std::vector<std::string_view> kJointNames = {
    "trunk_pitch", "r_ankle_pf", "l_ankle_pf", "r_knee_fe", "l_knee_fe",
    "r_hip_fe",    "l_hip_fe",   "r_hip_ab",   "l_hip_ab"};
const std::vector<std::string_view> kNoAxes = {};

// Modes that act on whole samples (an axis means nothing to them).
bool is_sample_mode(Mode m) { return m == Mode::off || m == Mode::delay || m == Mode::drop; }

std::vector<Mode> modes_of(TargetDevice d) {
  switch (d) {
    case TargetDevice::force_plate_left:
    case TargetDevice::force_plate_right:
    case TargetDevice::walker:
    case TargetDevice::joint_sensors:
      return {Mode::off, Mode::stuck, Mode::noise, Mode::drift, Mode::offset,
              Mode::nan, Mode::out_of_range, Mode::delay, Mode::drop};
    case TargetDevice::walker_left:
    case TargetDevice::walker_right:
      // The two handles share one sample (one stamp): losing or delaying samples is a
      // property of the walker as a whole.
      return {Mode::stuck, Mode::noise, Mode::drift, Mode::offset, Mode::nan, Mode::out_of_range};
    case TargetDevice::stimulator:
      return {Mode::channel_failure, Mode::status_error, Mode::readback_mismatch, Mode::link_lost};
    case TargetDevice::actuator: return {Mode::fault, Mode::stuck_pulling};
    case TargetDevice::control_loop: return {Mode::stall};
    case TargetDevice::estop_input: return {Mode::press};
    case TargetDevice::subject_engine: return {Mode::nan};
  }
  return {};
}

std::string_view unit_of(TargetDevice d) {
  switch (d) {
    case TargetDevice::force_plate_left:
    case TargetDevice::force_plate_right: return "N (N·m for mx, my, mz)";
    case TargetDevice::walker_left:
    case TargetDevice::walker_right:
    case TargetDevice::walker: return "N";
    case TargetDevice::joint_sensors: return "rad";
    default: return "";
  }
}

}  // namespace

std::string_view to_string(TargetDevice d) {
  for (const DeviceName& n : kDevices) {
    if (n.device == d) return n.name;
  }
  return "?";
}

std::string_view to_string(Mode m) {
  for (const ModeName& n : kModes) {
    if (n.mode == m) return n.name;
  }
  return "?";
}

std::optional<Mode> parse_mode(std::string_view text) {
  for (const ModeName& n : kModes) {
    if (n.name == text) return n.mode;
  }
  return std::nullopt;
}

bool is_sensor(TargetDevice d) {
  return d == TargetDevice::force_plate_left || d == TargetDevice::force_plate_right ||
         d == TargetDevice::walker_left || d == TargetDevice::walker_right || d == TargetDevice::walker ||
         d == TargetDevice::joint_sensors;
}

const std::vector<std::string_view>& axis_names(TargetDevice d) {
  switch (d) {
    case TargetDevice::force_plate_left:
    case TargetDevice::force_plate_right: return kPlateAxes;
    case TargetDevice::walker_left:
    case TargetDevice::walker_right:
    case TargetDevice::walker: return kHandleAxes;
    case TargetDevice::joint_sensors: return kJointNames;
    default: return kNoAxes;
  }
}

std::string allowed_modes(TargetDevice d) {
  std::string out;
  for (Mode m : modes_of(d)) {
    if (!out.empty()) out += " | ";
    out += to_string(m);
  }
  return out;
}

double default_out_of_range(TargetDevice d) {
  // 1e5 N is over a hundred body weights; 10 rad is more than a turn and a half of any joint.
  return d == TargetDevice::joint_sensors ? 10.0 : 1.0e5;
}

ParsedTarget parse_target(std::string_view text) {
  const auto fail = [&](std::string why) { return ParsedTarget{std::nullopt, std::move(why)}; };
  std::string known;
  for (const DeviceName& n : kDevices) {
    if (!known.empty()) known += ", ";
    known += n.name;
  }
  known += ", stimulator.channel.<n>";

  // The longest device name that prefixes the text, followed by nothing or a '.'.
  const DeviceName* best = nullptr;
  for (const DeviceName& n : kDevices) {
    if (text.substr(0, n.name.size()) != n.name) continue;
    if (text.size() > n.name.size() && text[n.name.size()] != '.') continue;
    if (best == nullptr || n.name.size() > best->name.size()) best = &n;
  }
  if (best == nullptr) return fail(fmt::format("unknown fault target '{}' (known: {})", text, known));

  Target t;
  t.device = best->device;
  t.text = std::string(text);
  if (text.size() == best->name.size()) return ParsedTarget{t, {}};
  const std::string_view rest = text.substr(best->name.size() + 1);

  if (t.device == TargetDevice::stimulator) {
    constexpr std::string_view kChannel = "channel.";
    if (rest.substr(0, kChannel.size()) != kChannel) {
      return fail(fmt::format("fault target '{}': after 'stimulator' only 'channel.<n>' may "
                              "follow", text));
    }
    const std::string_view digits = rest.substr(kChannel.size());
    int channel = 0;
    const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), channel);
    if (digits.empty() || ec != std::errc{} || end != digits.data() + digits.size() ||
        channel < 0) {
      return fail(fmt::format("fault target '{}': channel '{}' is not a whole number >= 0", text,
                              digits));
    }
    t.channel = channel;
    return ParsedTarget{t, {}};
  }

  const auto& axes = axis_names(t.device);
  if (axes.empty()) {
    return fail(fmt::format("fault target '{}': '{}' takes no axis or channel", text,
                            best->name));
  }
  for (std::size_t i = 0; i < axes.size(); ++i) {
    if (axes[i] == rest) {
      t.axis = i;
      return ParsedTarget{t, {}};
    }
  }
  std::string list;
  for (std::string_view a : axes) {
    if (!list.empty()) list += ", ";
    list += a;
  }
  return fail(fmt::format("fault target '{}': '{}' is not an axis of {} (known: {})", text, rest,
                          best->name, list));
}

std::string FaultSpec::describe() const {
  std::string out = fmt::format("{} {} at {:g} s", target.text, to_string(mode), to_seconds(onset));
  if (duration) out += fmt::format(" for {:g} s", to_seconds(*duration));
  if (magnitude) out += fmt::format(", magnitude {:g}", *magnitude);
  if (rate) out += fmt::format(", rate {:g}", *rate);
  if (direction) out += fmt::format(", direction {}", stance::to_string(*direction));
  return out;
}

std::vector<SpecProblem> check_spec(const FaultSpec& s) {
  std::vector<SpecProblem> out;
  const auto add = [&](std::string key, std::string rule) {
    out.push_back({std::move(key), std::move(rule)});
  };
  const TargetDevice d = s.target.device;
  const std::vector<Mode> modes = modes_of(d);
  bool accepted = false;
  for (Mode m : modes) accepted = accepted || m == s.mode;
  if (!accepted) {
    add("mode", fmt::format("{} accepts: {}", to_string(d), allowed_modes(d)));
    return out;  // the parameter rules below depend on a valid mode
  }
  if (s.target.axis && is_sample_mode(s.mode)) {
    add("fault", fmt::format("'{}' acts on whole samples: name the device without an axis",
                             to_string(s.mode)));
  }
  if (s.mode == Mode::channel_failure && !s.target.channel) {
    add("fault", "channel_failure needs a channel: stimulator.channel.<n>");
  }
  if (s.mode == Mode::link_lost && s.target.channel) {
    add("fault", "link_lost is the whole stimulator's: name 'stimulator' without a channel");
  }
  if (s.onset < 0) add("t_s", "must be >= 0");
  const bool engine = d == TargetDevice::subject_engine;

  // magnitude: required, optional or not allowed, and its range.
  enum class Need { none, optional, required };
  Need magnitude = Need::none;
  switch (s.mode) {
    case Mode::noise:
    case Mode::drift:
    case Mode::offset:
    case Mode::delay:
    case Mode::stuck_pulling: magnitude = Need::required; break;
    case Mode::out_of_range:
    case Mode::readback_mismatch: magnitude = Need::optional; break;
    default: break;
  }
  if (s.magnitude && magnitude == Need::none) {
    add("magnitude", fmt::format("'{}' takes no magnitude", to_string(s.mode)));
  } else if (!s.magnitude && magnitude == Need::required) {
    add("magnitude", fmt::format("'{}' needs a magnitude ({})", to_string(s.mode),
                                 s.mode == Mode::delay           ? "s"
                                 : s.mode == Mode::stuck_pulling ? "N"
                                 : s.mode == Mode::drift
                                     ? std::string(unit_of(d)) + " per second"
                                     : std::string(unit_of(d))));
  } else if (s.magnitude) {
    const double m = *s.magnitude;
    if (!std::isfinite(m)) {
      add("magnitude", "must be a finite number");
    } else if (s.mode == Mode::noise && !(m > 0.0)) {
      add("magnitude", "noise sigma must be > 0");
    } else if ((s.mode == Mode::drift || s.mode == Mode::offset) && m == 0.0) {
      add("magnitude", fmt::format("a {} of 0 is no fault", to_string(s.mode)));
    } else if (s.mode == Mode::delay && !(m > 0.0 && m <= 10.0)) {
      add("magnitude", "delay must be in (0, 10] s");
    } else if (s.mode == Mode::stuck_pulling && !(m > 0.0 && m <= 2000.0)) {
      add("magnitude", "pull force must be in (0, 2000] N");
    } else if (s.mode == Mode::readback_mismatch && !(std::fabs(m) >= 1.0 && std::fabs(m) <= 1000.0)) {
      add("magnitude", "readback difference must be in [1, 1000] µs (either sign)");
    }
  }

  // rate
  Need rate = Need::none;
  if (s.mode == Mode::drop) rate = Need::required;
  if ((s.mode == Mode::nan && !engine) || s.mode == Mode::out_of_range) rate = Need::optional;
  if (s.rate && engine) {
    add("rate", "subject_engine's state is corrupted once, at t_s: it takes no rate");
  } else if (s.rate && rate == Need::none) {
    add("rate", fmt::format("'{}' takes no rate", to_string(s.mode)));
  } else if (!s.rate && rate == Need::required) {
    add("rate", "drop needs a rate: the fraction of samples lost, in (0, 1]");
  } else if (s.rate && !(*s.rate > 0.0 && *s.rate <= 1.0)) {
    add("rate", "must be in (0, 1]");
  }

  if (s.duration && engine) {
    add("duration_s", "subject_engine's state is corrupted once, at t_s, and the subject's "
                      "engine fault latches: it takes no duration_s");
  } else if (s.duration && !(*s.duration > 0)) {
    add("duration_s", "must be > 0");
  }
  if (s.mode == Mode::stall && !s.duration) {
    add("duration_s", "stall needs duration_s: how long the control loop misses its ticks");
  }
  if (s.direction && s.mode != Mode::stuck_pulling) {
    add("direction", "only stuck_pulling takes a direction");
  }
  return out;
}

}  // namespace stance::sim::faults
