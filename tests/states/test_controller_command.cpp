// `controller cop|joint` (issue 14): the form, the quiet-standing rule, the joint sensors'
// guard, and what an accepted command changes (the Decision's controller and its time).
#include "bench.hpp"

namespace stance::states::testing {
namespace {

using config::ControllerMode;

TEST(ControllerCommandParse, ReadsBothModesAndRoundTrips) {
  for (const char* text : {"controller cop", "controller joint"}) {
    const Command c = parse(text);
    EXPECT_EQ(c.kind, Command::Kind::controller);
    EXPECT_EQ(to_string(c), text);
  }
  EXPECT_EQ(parse("controller joint").controller, ControllerMode::joint);
  EXPECT_EQ(parse("  controller\tcop ").controller, ControllerMode::cop);
}

TEST(ControllerCommandParse, RefusesOtherFormsNamingWhatWasExpected) {
  for (const char* text : {"controller", "controller ann", "controller cop joint", "controller COP"}) {
    const ParsedCommand p = parse_command(text);
    EXPECT_FALSE(p.command.has_value()) << text;
    EXPECT_NE(p.error.find("'controller' needs 'cop' or 'joint'"), std::string::npos) << p.error;
  }
}

TEST_F(Supervisor, ControllerStartsAsTheProfileSays) {
  EXPECT_EQ(d.controller, ControllerMode::cop);
  EXPECT_EQ(d.controller_since, -1);
  SupervisorConfig joint_cfg = cfg;
  joint_cfg.initial_controller = ControllerMode::joint;
  EXPECT_EQ(initial_decision(joint_cfg, true).controller, ControllerMode::joint);
  config::Profile p = test_profile();
  p.control.mode = ControllerMode::joint;
  EXPECT_EQ(make_supervisor_config(p).initial_controller, ControllerMode::joint);
}

TEST_F(Supervisor, AcceptedInQuietStandingSetsTheControllerAndItsTime) {
  reach_stand();
  const Update u = step("controller joint");
  EXPECT_EQ(u.decision.controller, ControllerMode::joint);
  EXPECT_EQ(u.decision.controller_since, t);
  EXPECT_EQ(u.decision.state, State::stand);
  const Event* e = find_reason(u.events, ReasonCode::command_controller);
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->kind, Event::Kind::transition);
  EXPECT_EQ(e->command, "controller joint");

  // The same controller again: accepted, nothing restarts.
  const Nanos since = d.controller_since;
  run_for(from_ms(100));
  const Update again = step("controller joint");
  EXPECT_EQ(again.decision.controller_since, since);
  ASSERT_NE(find_reason(again.events, ReasonCode::command_controller), nullptr);
  EXPECT_NE(find_reason(again.events, ReasonCode::command_controller)->why.text.find("already"),
            std::string::npos);

  const Update back = step("controller cop");
  EXPECT_EQ(back.decision.controller, ControllerMode::cop);
  EXPECT_EQ(back.decision.controller_since, t);
}

// Refused, with the reason, and the Decision exactly as without the command.
void expect_refused(const Decision& before, Nanos now, const SupervisorInputs& in,
                    const safety::FaultDemand& faults, const SupervisorConfig& cfg,
                    const char* text, ReasonCode code, const std::string& words) {
  const Update without = update(now, before, in, faults, std::nullopt, cfg);
  const Update with = update(now, before, in, faults, parse(text), cfg);
  const Event* e = find_reason(with.events, code);
  ASSERT_NE(e, nullptr) << text << ": no " << to_string(code);
  EXPECT_EQ(e->kind, Event::Kind::refused);
  EXPECT_NE(e->why.text.find(words), std::string::npos) << e->why.text;
  expect_same_decision(with.decision, without.decision);
  EXPECT_EQ(with.events.size(), without.events.size() + 1);
}

TEST_F(Supervisor, RefusedDuringEveryRampNamingIt) {
  ASSERT_EQ(step("stand").decision.state, State::stand);
  ASSERT_TRUE(d.ramp);
  expect_refused(d, t + kTick, in, faults, cfg, "controller joint",
                 ReasonCode::refused_not_quiet, "sit-to-stand ramp");
  run_for(cfg.sit_to_stand);
  ASSERT_EQ(step("lean forward").decision.state, State::lean_target);
  ASSERT_TRUE(d.ramp);
  expect_refused(d, t + kTick, in, faults, cfg, "controller joint",
                 ReasonCode::refused_not_quiet, "posture-change ramp");
  run_for(cfg.posture_change);
  ASSERT_FALSE(d.ramp);
  EXPECT_EQ(step("controller joint").decision.controller, ControllerMode::joint);
}

TEST_F(Supervisor, RefusedWhenDisturbedOrInFault) {
  reach_perturbed();
  expect_refused(d, t + kTick, in, faults, cfg, "controller joint",
                 ReasonCode::refused_not_quiet, "stand or lean-target");
}

TEST_F(Supervisor, JointRefusedWhileTheJointSensorsHaveAProblemCopIsNot) {
  reach_stand();
  in.joint_sensors_problem = "joint_sensors_stale: no sample for 120 ms";
  expect_refused(d, t + kTick, in, faults, cfg, "controller joint",
                 ReasonCode::refused_joint_sensors, "joint_sensors_stale: no sample for 120 ms");
  // Going back to the CoP controller never needs the joint sensors.
  in.joint_sensors_problem.reset();
  ASSERT_EQ(step("controller joint").decision.controller, ControllerMode::joint);
  in.joint_sensors_problem = "joint_sensors_not_finite";
  EXPECT_EQ(step("controller cop").decision.controller, ControllerMode::cop);
}

}  // namespace
}  // namespace stance::states::testing
