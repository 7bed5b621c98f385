#pragma once
// The supervisor's vocabulary: states, fault actions, operator commands, reasons, events and
// the Decision it hands to the controller each tick. Spelled as design.md spells them, because
// recordings and telemetry carry these strings.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/geometry.hpp"
#include "core/pull.hpp"
#include "config/profile.hpp"
#include "core/time.hpp"
#include "safety/fault_action.hpp"

namespace stance::states {

enum class State : std::uint8_t { sit, stand, lean_target, perturbed, recovery, fault, count };
std::string_view to_string(State s);  // "sit", "stand", "lean-target", ...
std::optional<State> parse_state(std::string_view s);

using safety::FaultAction;

struct Command {
  enum class Kind : std::uint8_t { stand, sit, lean, erect, pull, feedback, ack, estop, controller };
  Kind kind = Kind::estop;
  std::string posture;                          // lean
  PullDirection direction = PullDirection::fo;  // pull
  double pct_bw = 0.0;                          // pull
  bool feedback_on = false;                     // feedback
  config::ControllerMode controller = config::ControllerMode::cop;  // controller
  // pull without a magnitude: use the profile's protocol magnitude for `direction`
  // (seed 001 §2.6.2 ran fixed per-direction magnitudes per subject).
  bool protocol_magnitude = false;
};
std::string to_string(const Command& c);  // canonical text, parses back to the same command

struct ParsedCommand {
  std::optional<Command> command;
  std::string error;  // names what was wrong when command is empty
};
// "stand", "sit", "lean forward-right", "erect", "pull FO 3", "feedback on", "ack", "estop",
// "controller cop|joint".
ParsedCommand parse_command(std::string_view line);

enum class ReasonCode : std::uint16_t {
  none,
  // accepted transitions
  command_stand,
  command_sit,
  command_lean,
  command_erect,
  command_pull,
  command_feedback,
  command_ack,
  command_estop,
  command_controller,
  disturbance_detected,
  disturbance_ended,
  settled,
  settled_outside_tolerance,
  recovery_timeout,
  fault_raised,
  ramp_finished,
  warning,          // a warn demand started (no state change)
  warning_cleared,  // the warn demand is gone
  // refusals
  refused_seated,
  refused_standing,
  refused_erect,
  refused_disturbed,
  refused_fault,
  refused_ack_first,
  refused_no_fault,
  refused_cause_present,
  refused_pre_stand_check,
  refused_unknown_posture,
  refused_bad_argument,
  refused_ramping,  // pull while a ramp is running: seed 001 §2.6.1 pulls only at quiet stance
  // controller cop|joint outside quiet standing (stand or lean-target, no ramp): a switch
  // blends two controllers' outputs, which is only bumpless while neither is moving fast.
  refused_not_quiet,
  refused_joint_sensors,  // controller joint while the joint sensors are missing or failed
};
std::string_view to_string(ReasonCode r);

struct Reason {
  ReasonCode code = ReasonCode::none;
  std::string text;
};

struct Event {
  enum class Kind : std::uint8_t { transition, refused, fault_raised, fault_cleared, warning, info };
  Kind kind = Kind::info;
  Nanos t = 0;
  State from = State::sit;
  State to = State::sit;
  Reason why;
  std::string command;  // the command text, for transitions and refusals caused by one
};
std::string_view to_string(Event::Kind k);

// Which ramp is running. Sit-to-stand and stand-to-sit run open loop; a posture change
// (lean, erect, ack back to erect) runs with feedback, target and baseline moving together.
enum class RampKind : std::uint8_t { none, sit_to_stand, stand_to_sit, posture_change, controlled_sit };
std::string_view to_string(RampKind k);

// What the supervisor decided this tick. Plain data; the controller turns it into a
// StimRequest. Baselines are per muscle in profile order, in µs (not yet whole: the
// interlock rounds at the stimulator edge).
struct Decision {
  State state = State::sit;
  FaultAction action = FaultAction::none;  // in fault: the latched action; else none/warn
  Reason why;                              // of the last accepted change
  Nanos since = 0;                         // when the state was entered

  // A ramp (sit-to-stand, stand-to-sit, posture change, controlled sit) is a phase inside
  // the state: baseline and target move linearly from *_from to *_to over [start, start+dur].
  bool ramp = false;
  RampKind ramp_kind = RampKind::none;
  Nanos ramp_start = 0;
  Nanos ramp_duration = 0;
  std::vector<double> baseline_from_us;
  std::vector<double> baseline_to_us;
  Vec2 target_from_mm{};
  Vec2 target_to_mm{};

  std::size_t posture = 0;    // index into Profile::postures of the posture held or ramped to
  bool feedback_on = false;   // operator's choice; the controller also needs a closed-loop state
  bool feedback_frozen = false;  // hold_baseline: feedback output ignored, baseline only
  // The closed-loop controller the operator selected ([control] mode, `controller` command)
  // and when it was last changed (-1: the profile's, never changed). The control loop blends
  // from the previous controller over [control] blend_s from that time.
  config::ControllerMode controller = config::ControllerMode::cop;
  Nanos controller_since = -1;

  State resume_state = State::stand;  // perturbed/recovery return here
  Nanos disturbance_since = -1;       // onset of the disturbance being handled (-1: none)
  double peak_cop_error_mm = 0.0;     // largest |CoP - target| since that onset
  Nanos cop_over_since = -1;          // detector: CoP error over threshold since (-1: not)
  Nanos walker_over_since = -1;       // detector: walker change over threshold since
  Nanos quiet_since = -1;             // recovery: CoP slow since
  Nanos warn_absent_since = -1;       // warn reported: its cause gone since (-1: present)
  std::optional<PullProfile> fire_pull;  // set on the tick a pull is accepted

  // Set by update() for to_setpoint(): whether the controller runs closed loop this tick,
  // and whether it just started to (the PID integrators restart from zero then).
  bool closed_loop = false;
  bool reset_integrators = false;

  double ramp_alpha(Nanos now) const;             // 0..1 progress of the ramp
  std::vector<double> baseline_at(Nanos now) const;
  void baseline_at(Nanos now, std::vector<double>& out) const;  // allocation-free form
  Vec2 target_at(Nanos now) const;
};

}  // namespace stance::states
