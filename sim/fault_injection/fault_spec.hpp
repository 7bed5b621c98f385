#pragma once
// The vocabulary of fault injection (issue 4, "Fault injection"): which simulated device a
// fault hits, how it misbehaves, when and for how long. Plain data plus the rules a scenario
// file is validated against, so the scenario loader and the injector agree on one set.
//
// Target grammar (as written in a scenario file):
//   force_plate.left[.<axis>]   force_plate.right[.<axis>]     axis: fx fy fz mx my mz
//   walker[.<axis>]  walker.left[.<axis>]  walker.right[.<axis>] axis: x y z
//   joint_sensors[.<joint>]     joint: trunk_pitch r_ankle_pf l_ankle_pf r_knee_fe l_knee_fe
//                                       r_hip_fe l_hip_fe r_hip_ab l_hip_ab
//   stimulator   stimulator.channel.<n>   actuator   control_loop   estop_input
//   subject_engine   (the 3-D subject's physics engine, issue 13 "Bad input")
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/pull.hpp"
#include "core/time.hpp"

namespace stance::sim::faults {

enum class TargetDevice : std::uint8_t {
  force_plate_left,
  force_plate_right,
  walker_left,
  walker_right,
  walker,  // both handles
  joint_sensors,
  stimulator,
  actuator,
  control_loop,
  estop_input,
  // The simulated subject's physics engine (rung 2 only, sim/mujoco/): its state corrupted.
  subject_engine,
};
std::string_view to_string(TargetDevice d);  // "force_plate.left", ...

enum class Mode : std::uint8_t {
  // sensors
  off,           // no samples: read() keeps the old sample (error when nothing is delivered)
  stuck,         // values frozen at the onset; stamps and sequence numbers keep advancing
  noise,         // + white Gaussian noise, sigma = magnitude
  drift,         // + magnitude per second since the onset
  offset,        // + magnitude
  nan,           // value NaN (in a fraction `rate` of samples, default all); subject_engine:
                 // NaN written once into the engine's velocities at the onset
  out_of_range,  // value = magnitude (default far outside any physical range)
  delay,         // every sample arrives `magnitude` seconds late (stamped when taken)
  drop,          // a fraction `rate` of samples is lost
  // stimulator
  channel_failure,    // a channel delivers nothing and reports output_error
  status_error,       // the device (or a channel: electrode_error) reports an error
  readback_mismatch,  // the applied PW read back differs from the command by magnitude µs
  link_lost,          // the status says the link to the stimulator is lost
  // actuator
  fault,          // reports fault; refuses to play
  stuck_pulling,  // pulls magnitude N towards `direction` and does not let go
  // control loop
  stall,  // no control tick for duration_s
  // e-stop input
  press,  // the e-stop button is pressed (held for duration_s; absent: to the end)
};
std::string_view to_string(Mode m);
std::optional<Mode> parse_mode(std::string_view text);

bool is_sensor(TargetDevice d);

struct Target {
  TargetDevice device = TargetDevice::force_plate_left;
  std::optional<int> channel;       // stimulator.channel.<n>
  std::optional<std::size_t> axis;  // index into the device's axis names (axis_names())
  std::string text;                 // as written, for reports
};

// The axis (or joint) names a sensor device accepts after its name; empty for others.
const std::vector<std::string_view>& axis_names(TargetDevice d);

struct ParsedTarget {
  std::optional<Target> target;
  std::string error;  // names what was wrong when target is empty
};
ParsedTarget parse_target(std::string_view text);

struct FaultSpec {
  Target target;
  Mode mode = Mode::off;
  Nanos onset = 0;
  std::optional<Nanos> duration;    // absent: to the end of the run
  std::optional<double> magnitude;  // in the target's own unit (see docs/scenarios.md)
  std::optional<double> rate;       // 0-1
  std::optional<PullDirection> direction;  // stuck_pulling only

  bool active_at(Nanos t) const {
    return t >= onset && (!duration || t < onset + *duration);
  }
  std::string describe() const;  // "force_plate.left stuck from 12 s for 2 s"
};

// One broken rule of a fault entry: which parameter ("mode", "magnitude", ...) and the rule.
struct SpecProblem {
  std::string key;
  std::string rule;
};

// Whether the target accepts the mode, and whether the mode has the parameters it needs and
// no others. Empty when the spec is valid. Channels are checked against a profile by the
// injector (fault_injector.hpp), which knows the stimulator's channels.
std::vector<SpecProblem> check_spec(const FaultSpec& spec);

// The modes a device accepts, "a | b | c", for error messages.
std::string allowed_modes(TargetDevice d);

// out_of_range's value when no magnitude is given: far outside anything the device measures
// (N or N·m for plates and handles, rad for joint angles).
double default_out_of_range(TargetDevice d);
// readback_mismatch's difference when no magnitude is given, µs.
constexpr double kDefaultReadbackMismatchUs = 20.0;

}  // namespace stance::sim::faults
