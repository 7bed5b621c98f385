// design.md's command matrix, cell for cell: rows are the state now, columns the command.
// A cell either refuses with the matrix's reason or names the action; actions check their
// own guards (pre-stand checks, posture names, pull bounds) and refuse with a reason too.
#include <array>
#include <cmath>

#include "states/tick.hpp"

namespace stance::states::detail {

namespace {

enum class Action : std::uint8_t {
  refuse,
  stand_up,        // sit-to-stand ramp
  sit_down,        // stand-to-sit ramp
  lean,            // to posture P, target and baseline together
  erect,           // back to the erect posture
  pull,            // fire the perturbation
  set_feedback,
  ack,
  estop,
  controlled_sit,  // sit while in fault: ramp down, still fault
  select_controller,  // cop | joint, quiet standing only
};

struct Cell {
  Action action = Action::refuse;
  ReasonCode refusal = ReasonCode::none;
};
constexpr Cell go(Action a) { return {a, ReasonCode::none}; }
constexpr Cell no(ReasonCode r) { return {Action::refuse, r}; }

constexpr std::size_t kStates = static_cast<std::size_t>(State::count);
constexpr std::size_t kCommands = 9;  // Command::Kind stand .. controller

using enum ReasonCode;
// Columns in Command::Kind order:  stand  sit  lean P  erect  pull  feedback  ack  estop
//                                  controller
constexpr std::array<std::array<Cell, kCommands>, kStates> kMatrix = {{
    /* sit         */ {go(Action::stand_up), no(refused_seated), no(refused_seated),
                       no(refused_seated), no(refused_seated), go(Action::set_feedback),
                       no(refused_no_fault), go(Action::estop), no(refused_not_quiet)},
    /* stand       */ {no(refused_standing), go(Action::sit_down), go(Action::lean),
                       no(refused_erect), go(Action::pull), go(Action::set_feedback),
                       no(refused_no_fault), go(Action::estop), go(Action::select_controller)},
    /* lean-target */ {no(refused_standing), go(Action::sit_down), go(Action::lean),
                       go(Action::erect), go(Action::pull), go(Action::set_feedback),
                       no(refused_no_fault), go(Action::estop), go(Action::select_controller)},
    /* perturbed   */ {no(refused_disturbed), go(Action::sit_down), no(refused_disturbed),
                       no(refused_disturbed), no(refused_disturbed), go(Action::set_feedback),
                       no(refused_no_fault), go(Action::estop), no(refused_not_quiet)},
    /* recovery    */ {no(refused_disturbed), go(Action::sit_down), no(refused_disturbed),
                       no(refused_disturbed), no(refused_disturbed), go(Action::set_feedback),
                       no(refused_no_fault), go(Action::estop), no(refused_not_quiet)},
    /* fault       */ {no(refused_ack_first), go(Action::controlled_sit), no(refused_ack_first),
                       no(refused_ack_first), no(refused_fault), no(refused_fault),
                       go(Action::ack), go(Action::estop), no(refused_not_quiet)},
}};

// The matrix's words first, then what the operator can do about it.
std::string refusal_text(ReasonCode r) {
  switch (r) {
    case refused_seated: return "seated: stand up first";
    case refused_standing: return "standing: already standing";
    case refused_erect: return "erect: already in the erect posture";
    case refused_disturbed: return "disturbed: wait until the CoP has settled";
    case refused_fault: return "fault: not available until the fault is acknowledged";
    case refused_ack_first: return "ack first: the fault is latched";
    case refused_no_fault: return "no fault: nothing to acknowledge";
    case refused_not_quiet:
      return "not quiet standing: the controller can be changed in stand or lean-target only";
    default: return std::string(to_string(r));
  }
}

void stand_up(Tick& t) {
  if (t.in.pre_stand_failure) {
    refuse(t, refused_pre_stand_check, "pre-stand check failed: " + *t.in.pre_stand_failure);
    return;
  }
  const std::size_t erect = t.cfg.erect_index;
  start_ramp(t, RampKind::sit_to_stand, t.cfg.sit_to_stand, t.cfg.posture_baseline_us[erect],
             t.cfg.posture_target_mm[erect]);
  t.d.posture = erect;
  transition(t, State::stand,
             Reason{command_stand, "stand: ramp to the erect baseline over " +
                                       fixed(to_seconds(t.cfg.sit_to_stand), 1) + " s"});
}

void sit_down(Tick& t) {
  start_ramp_to_zero(t, RampKind::stand_to_sit, t.cfg.stand_to_sit);
  transition(t, State::sit,
             Reason{command_sit, "sit: ramp to zero over " +
                                     fixed(to_seconds(t.cfg.stand_to_sit), 1) + " s"});
}

void change_posture(Tick& t, std::size_t posture, State to, ReasonCode code) {
  start_ramp(t, RampKind::posture_change, t.cfg.posture_change, t.cfg.posture_baseline_us[posture],
             t.cfg.posture_target_mm[posture]);
  t.d.posture = posture;
  transition(t, to,
             Reason{code, "posture " + t.cfg.posture_names[posture] + ": target and baseline ramp over " +
                              fixed(to_seconds(t.cfg.posture_change), 1) + " s"});
}

void lean(Tick& t, const Command& cmd) {
  const std::size_t p = t.cfg.find_posture(cmd.posture);
  if (p == t.cfg.posture_names.size()) {
    refuse(t, refused_unknown_posture,
           "unknown posture '" + cmd.posture + "' (known: " + t.cfg.known_postures() + ")");
    return;
  }
  if (p == t.cfg.erect_index) {
    refuse(t, refused_bad_argument, "'" + cmd.posture + "' is not a lean: use 'erect'");
    return;
  }
  change_posture(t, p, State::lean_target, command_lean);
}

void pull(Tick& t, const Command& cmd) {
  // Seed 001 §2.6.1: pulls were applied once the subject held the target at quiet stance.
  if (t.d.ramp) {
    refuse(t, refused_ramping,
           "ramping: wait until the " + std::string(to_string(t.d.ramp_kind)) + " ramp finishes");
    return;
  }
  const std::string dir(to_string(cmd.direction));
  const double pct = cmd.protocol_magnitude ? t.cfg.pull_pct_bw(cmd.direction) : cmd.pct_bw;
  if (!std::isfinite(pct) || pct <= 0.0) {
    refuse(t, refused_bad_argument,
           cmd.protocol_magnitude
               ? "no protocol magnitude for " + dir + " in the profile's pulls"
               : "pull magnitude " + fixed(pct, 2) + " % BW must be finite and > 0");
    return;
  }
  if (pct > t.cfg.max_pull_pct_bw) {
    refuse(t, refused_bad_argument,
           "pull " + fixed(pct, 2) + " % BW exceeds the " + fixed(t.cfg.max_pull_pct_bw, 1) +
               " % BW bound");
    return;
  }
  const double peak_n = pct / 100.0 * t.cfg.weight_n;
  t.d.fire_pull = PullProfile{cmd.direction, peak_n, PullShape{}};
  transition(t, t.d.state,
             Reason{command_pull, "pull " + dir + " " + fixed(pct, 2) + " % BW = " +
                                      fixed(peak_n, 1) + " N"});
}

void set_feedback(Tick& t, const Command& cmd) {
  t.d.feedback_on = cmd.feedback_on;
  transition(t, t.d.state,
             Reason{command_feedback, cmd.feedback_on ? "feedback on" : "feedback off"});
}

void ack(Tick& t) {
  if (t.faults.latching_cause_present) {
    refuse(t, refused_cause_present,
           "cause present: " + (t.faults.reason.empty() ? std::string("a latching fault is raised")
                                                        : t.faults.reason));
    return;
  }
  if (!heading_to_zero(t.d)) {
    // Only hold_baseline keeps standing stimulation on: back to erect from where it is.
    const std::size_t erect = t.cfg.erect_index;
    start_ramp(t, RampKind::posture_change, t.cfg.posture_change,
               t.cfg.posture_baseline_us[erect], t.cfg.posture_target_mm[erect]);
    t.d.posture = erect;
    transition(t, State::stand,
               Reason{command_ack, "ack: fault cleared, ramping from the held baseline to erect"},
               Event::Kind::fault_cleared);
    return;
  }
  if (t.d.ramp) {
    refuse(t, refused_cause_present, "cause present: stimulation is still ramping down");
    return;
  }
  if (!t.in.stimulation_at_zero) {
    refuse(t, refused_cause_present,
           "cause present: the stimulator does not report 0 on every channel yet");
    return;
  }
  transition(t, State::sit, Reason{command_ack, "ack: fault cleared, stimulation at zero"},
             Event::Kind::fault_cleared);
}

// Quiet standing only (the matrix admits stand and lean-target; a ramp is refused here):
// the control loop blends the two controllers' outputs over blend_s, which keeps the
// request continuous only while the baseline and target are still.
void select_controller(Tick& t, const Command& cmd) {
  const std::string name = config::to_string(cmd.controller);
  if (t.d.ramp) {
    refuse(t, refused_not_quiet,
           "not quiet standing: wait until the " + std::string(to_string(t.d.ramp_kind)) +
               " ramp finishes");
    return;
  }
  if (cmd.controller == config::ControllerMode::joint && t.in.joint_sensors_problem) {
    refuse(t, refused_joint_sensors, "joint sensors: " + *t.in.joint_sensors_problem);
    return;
  }
  if (cmd.controller == t.d.controller) {
    transition(t, t.d.state, Reason{command_controller, "controller " + name + ": already running"});
    return;
  }
  t.d.controller = cmd.controller;
  t.d.controller_since = t.now;
  transition(t, t.d.state, Reason{command_controller, "controller " + name + ": blending in"});
}

void controlled_sit(Tick& t) {
  Decision& d = t.d;
  // The operator chose to sit: the latched action becomes at least controlled_sit, so ack
  // afterwards leads to sit, never back to standing.
  d.action = std::max(d.action, safety::FaultAction::controlled_sit);
  if (!heading_to_zero(d)) start_ramp_to_zero(t, RampKind::controlled_sit, t.cfg.stand_to_sit);
  transition(t, State::fault, Reason{command_sit, "controlled ramp down, still fault"});
}

}  // namespace

void handle_command(Tick& t, const Command& cmd) {
  t.command_text = to_string(cmd);
  const auto row = static_cast<std::size_t>(t.d.state);
  const auto column = static_cast<std::size_t>(cmd.kind);
  const Cell cell = row < kStates && column < kCommands ? kMatrix[row][column] : Cell{};
  switch (cell.action) {
    case Action::refuse: refuse(t, cell.refusal, refusal_text(cell.refusal)); break;
    case Action::stand_up: stand_up(t); break;
    case Action::sit_down: sit_down(t); break;
    case Action::lean: lean(t, cmd); break;
    case Action::erect: change_posture(t, t.cfg.erect_index, State::stand, command_erect); break;
    case Action::pull: pull(t, cmd); break;
    case Action::set_feedback: set_feedback(t, cmd); break;
    case Action::ack: ack(t); break;
    case Action::estop:
      latch_fault(t, safety::FaultAction::stim_off, Reason{command_estop, "estop: stimulation off now"});
      break;
    case Action::controlled_sit: controlled_sit(t); break;
    case Action::select_controller: select_controller(t, cmd); break;
  }
  t.command_text.clear();
}

}  // namespace stance::states::detail
