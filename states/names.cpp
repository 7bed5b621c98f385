// Spellings of the supervisor's enums. States are spelled as design.md spells them
// ("lean-target"), because recordings, telemetry and the operator console carry them.
#include <array>

#include "states/types.hpp"

namespace stance::states {

namespace {
constexpr std::array<std::string_view, static_cast<std::size_t>(State::count)> kStateNames = {
    "sit", "stand", "lean-target", "perturbed", "recovery", "fault"};
}  // namespace

std::string_view to_string(State s) {
  const auto i = static_cast<std::size_t>(s);
  return i < kStateNames.size() ? kStateNames[i] : std::string_view{"?"};
}

std::optional<State> parse_state(std::string_view s) {
  for (std::size_t i = 0; i < kStateNames.size(); ++i) {
    if (kStateNames[i] == s) return static_cast<State>(i);
  }
  return std::nullopt;
}

std::string_view to_string(ReasonCode r) {
  switch (r) {
    case ReasonCode::none: return "none";
    case ReasonCode::command_stand: return "command_stand";
    case ReasonCode::command_sit: return "command_sit";
    case ReasonCode::command_lean: return "command_lean";
    case ReasonCode::command_erect: return "command_erect";
    case ReasonCode::command_pull: return "command_pull";
    case ReasonCode::command_feedback: return "command_feedback";
    case ReasonCode::command_ack: return "command_ack";
    case ReasonCode::command_estop: return "command_estop";
    case ReasonCode::command_controller: return "command_controller";
    case ReasonCode::disturbance_detected: return "disturbance_detected";
    case ReasonCode::disturbance_ended: return "disturbance_ended";
    case ReasonCode::settled: return "settled";
    case ReasonCode::settled_outside_tolerance: return "settled_outside_tolerance";
    case ReasonCode::recovery_timeout: return "recovery_timeout";
    case ReasonCode::fault_raised: return "fault_raised";
    case ReasonCode::ramp_finished: return "ramp_finished";
    case ReasonCode::warning: return "warning";
    case ReasonCode::warning_cleared: return "warning_cleared";
    case ReasonCode::refused_seated: return "refused_seated";
    case ReasonCode::refused_standing: return "refused_standing";
    case ReasonCode::refused_erect: return "refused_erect";
    case ReasonCode::refused_disturbed: return "refused_disturbed";
    case ReasonCode::refused_fault: return "refused_fault";
    case ReasonCode::refused_ack_first: return "refused_ack_first";
    case ReasonCode::refused_no_fault: return "refused_no_fault";
    case ReasonCode::refused_cause_present: return "refused_cause_present";
    case ReasonCode::refused_pre_stand_check: return "refused_pre_stand_check";
    case ReasonCode::refused_unknown_posture: return "refused_unknown_posture";
    case ReasonCode::refused_bad_argument: return "refused_bad_argument";
    case ReasonCode::refused_ramping: return "refused_ramping";
    case ReasonCode::refused_not_quiet: return "refused_not_quiet";
    case ReasonCode::refused_joint_sensors: return "refused_joint_sensors";
  }
  return "?";
}

std::string_view to_string(Event::Kind k) {
  switch (k) {
    case Event::Kind::transition: return "transition";
    case Event::Kind::refused: return "refused";
    case Event::Kind::fault_raised: return "fault_raised";
    case Event::Kind::fault_cleared: return "fault_cleared";
    case Event::Kind::warning: return "warning";
    case Event::Kind::info: return "info";
  }
  return "?";
}

std::string_view to_string(RampKind k) {
  switch (k) {
    case RampKind::none: return "none";
    case RampKind::sit_to_stand: return "sit-to-stand";
    case RampKind::stand_to_sit: return "stand-to-sit";
    case RampKind::posture_change: return "posture-change";
    case RampKind::controlled_sit: return "controlled-sit";
  }
  return "?";
}

}  // namespace stance::states
