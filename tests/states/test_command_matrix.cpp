// design.md's command matrix, every cell: 6 states x 9 commands. Each row walks the
// supervisor into the state by stepping time, sends the command, and checks the cell:
// the state reached and the reason, or the refusal reason with nothing changed.
#include "bench.hpp"

namespace stance::states::testing {
namespace {

struct Cell {
  State from;
  const char* command;
  std::optional<State> to;  // empty: refused
  ReasonCode code;          // accepted reason or refusal reason
};

std::ostream& operator<<(std::ostream& os, const Cell& c) {
  return os << to_string(c.from) << " + '" << c.command << "'";
}

using enum ReasonCode;
constexpr State kSit = State::sit, kStand = State::stand, kLean = State::lean_target,
                kPert = State::perturbed, kRec = State::recovery, kFault = State::fault;

const Cell kMatrix[] = {
    // sit
    {kSit, "stand", kStand, command_stand},
    {kSit, "sit", std::nullopt, refused_seated},
    {kSit, "lean forward", std::nullopt, refused_seated},
    {kSit, "erect", std::nullopt, refused_seated},
    {kSit, "pull FO 3", std::nullopt, refused_seated},
    {kSit, "feedback off", kSit, command_feedback},
    {kSit, "ack", std::nullopt, refused_no_fault},
    {kSit, "estop", kFault, command_estop},
    {kSit, "controller joint", std::nullopt, refused_not_quiet},
    // stand
    {kStand, "stand", std::nullopt, refused_standing},
    {kStand, "sit", kSit, command_sit},
    {kStand, "lean forward", kLean, command_lean},
    {kStand, "erect", std::nullopt, refused_erect},
    {kStand, "pull FO 3", kStand, command_pull},
    {kStand, "feedback off", kStand, command_feedback},
    {kStand, "ack", std::nullopt, refused_no_fault},
    {kStand, "estop", kFault, command_estop},
    {kStand, "controller joint", kStand, command_controller},
    // lean-target (reached by leaning forward)
    {kLean, "stand", std::nullopt, refused_standing},
    {kLean, "sit", kSit, command_sit},
    {kLean, "lean forward-right", kLean, command_lean},
    {kLean, "erect", kStand, command_erect},
    {kLean, "pull BA 2", kLean, command_pull},
    {kLean, "feedback off", kLean, command_feedback},
    {kLean, "ack", std::nullopt, refused_no_fault},
    {kLean, "estop", kFault, command_estop},
    {kLean, "controller joint", kLean, command_controller},
    // perturbed
    {kPert, "stand", std::nullopt, refused_disturbed},
    {kPert, "sit", kSit, command_sit},
    {kPert, "lean forward", std::nullopt, refused_disturbed},
    {kPert, "erect", std::nullopt, refused_disturbed},
    {kPert, "pull FO 3", std::nullopt, refused_disturbed},
    {kPert, "feedback off", kPert, command_feedback},
    {kPert, "ack", std::nullopt, refused_no_fault},
    {kPert, "estop", kFault, command_estop},
    {kPert, "controller joint", std::nullopt, refused_not_quiet},
    // recovery
    {kRec, "stand", std::nullopt, refused_disturbed},
    {kRec, "sit", kSit, command_sit},
    {kRec, "lean forward", std::nullopt, refused_disturbed},
    {kRec, "erect", std::nullopt, refused_disturbed},
    {kRec, "pull FO 3", std::nullopt, refused_disturbed},
    {kRec, "feedback off", kRec, command_feedback},
    {kRec, "ack", std::nullopt, refused_no_fault},
    {kRec, "estop", kFault, command_estop},
    {kRec, "controller joint", std::nullopt, refused_not_quiet},
    // fault (hold_baseline, cause cleared)
    {kFault, "stand", std::nullopt, refused_ack_first},
    {kFault, "sit", kFault, command_sit},
    {kFault, "lean forward", std::nullopt, refused_ack_first},
    {kFault, "erect", std::nullopt, refused_ack_first},
    {kFault, "pull FO 3", std::nullopt, refused_fault},
    {kFault, "feedback off", std::nullopt, refused_fault},
    {kFault, "ack", kStand, command_ack},
    {kFault, "estop", kFault, command_estop},
    {kFault, "controller joint", std::nullopt, refused_not_quiet},
};

class CommandMatrix : public Supervisor, public ::testing::WithParamInterface<Cell> {};

TEST_P(CommandMatrix, Cell) {
  const Cell& cell = GetParam();
  reach(cell.from);
  ASSERT_EQ(d.state, cell.from);
  const Command cmd = parse(cell.command);

  // The same tick without the command: what "changes nothing" is compared against.
  const Nanos now = t + kTick;
  const Update without = update(now, d, in, faults, std::nullopt, cfg);
  const Update with = update(now, d, in, faults, cmd, cfg);

  const Event* e = find_reason(with.events, cell.code);
  ASSERT_NE(e, nullptr) << "no event with reason " << to_string(cell.code);
  EXPECT_EQ(e->command, to_string(cmd));
  EXPECT_FALSE(e->why.text.empty());
  EXPECT_EQ(e->t, now);
  if (cell.to) {
    EXPECT_NE(e->kind, Event::Kind::refused);
    EXPECT_EQ(with.decision.state, *cell.to);
    EXPECT_EQ(e->to, *cell.to);
    EXPECT_EQ(with.decision.why.code, cell.code);
  } else {
    EXPECT_EQ(e->kind, Event::Kind::refused);
    EXPECT_EQ(e->from, cell.from);
    expect_same_decision(with.decision, without.decision);
    EXPECT_EQ(with.events.size(), without.events.size() + 1);  // only the refusal added
  }
}

INSTANTIATE_TEST_SUITE_P(DesignMd, CommandMatrix, ::testing::ValuesIn(kMatrix));

TEST(CommandMatrixTable, CoversEveryStateAndCommand) {
  constexpr int kCommands = 9;
  bool seen[static_cast<int>(State::count)][kCommands] = {};
  for (const Cell& c : kMatrix) {
    const auto kind = parse(c.command).kind;
    seen[static_cast<int>(c.from)][static_cast<int>(kind)] = true;
  }
  for (int s = 0; s < static_cast<int>(State::count); ++s) {
    for (int k = 0; k < kCommands; ++k) EXPECT_TRUE(seen[s][k]) << "state " << s << " command " << k;
  }
}

// Side effects the matrix names beyond the state.
TEST_F(Supervisor, AcceptedCellsDoWhatTheMatrixSays) {
  reach_stand();
  step("pull FO 3");
  ASSERT_TRUE(d.fire_pull.has_value());
  EXPECT_EQ(d.fire_pull->direction, PullDirection::fo);
  EXPECT_DOUBLE_EQ(d.fire_pull->peak_n, 0.03 * 60.0 * 9.81);
  step();
  EXPECT_FALSE(d.fire_pull.has_value()) << "a pull fires on one tick only";

  step("feedback off");
  EXPECT_FALSE(d.feedback_on);
  EXPECT_EQ(d.state, State::stand);

  step("estop");
  EXPECT_EQ(d.state, State::fault);
  EXPECT_EQ(d.action, FaultAction::stim_off);
  expect_baseline(to_setpoint(d, t).baseline_us, kZero);
  EXPECT_FALSE(d.ramp) << "stim_off goes to zero at once, no ramp";
}

TEST_F(Supervisor, PreStandCheckRefusalNamesTheCheck) {
  in.pre_stand_failure = "walker_load";
  const Update u = step("stand");
  EXPECT_EQ(u.decision.state, State::sit);
  const Event* e = find_event(u.events, Event::Kind::refused);
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->why.code, ReasonCode::refused_pre_stand_check);
  EXPECT_NE(e->why.text.find("walker_load"), std::string::npos) << e->why.text;
  in.pre_stand_failure.reset();
  EXPECT_EQ(step("stand").decision.state, State::stand);
}

TEST_F(Supervisor, UnknownPostureIsRefusedNamingItAndTheKnownOnes) {
  reach_stand();
  const Decision before_tick = d;
  const Nanos now = t + kTick;
  const Update without = update(now, before_tick, in, faults, std::nullopt, cfg);
  const Update u = update(now, before_tick, in, faults, parse("lean sideways"), cfg);
  const Event* e = find_event(u.events, Event::Kind::refused);
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->why.code, ReasonCode::refused_unknown_posture);
  EXPECT_NE(e->why.text.find("sideways"), std::string::npos) << e->why.text;
  EXPECT_NE(e->why.text.find("erect, forward, forward-right"), std::string::npos) << e->why.text;
  expect_same_decision(u.decision, without.decision);
}

TEST_F(Supervisor, LeanErectIsRefusedPointingToErect) {
  reach_stand();
  const Update u = step("lean erect");
  EXPECT_EQ(u.decision.state, State::stand);
  const Event* e = find_event(u.events, Event::Kind::refused);
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->why.code, ReasonCode::refused_bad_argument);
}

}  // namespace
}  // namespace stance::states::testing
