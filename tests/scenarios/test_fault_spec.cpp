// The fault vocabulary: target strings, modes and the parameter rules a scenario file is
// validated against.
#include <gtest/gtest.h>

#include "core/sensors.hpp"
#include "sim/fault_injection/fault_spec.hpp"

namespace stance::sim::faults {
namespace {

FaultSpec spec(std::string_view target, Mode mode) {
  ParsedTarget t = parse_target(target);
  EXPECT_TRUE(t.target) << t.error;
  FaultSpec s;
  s.target = *t.target;
  s.mode = mode;
  s.onset = from_seconds(1.0);
  return s;
}

bool names(const std::vector<SpecProblem>& problems, std::string_view key) {
  for (const SpecProblem& p : problems) {
    if (p.key == key) return true;
  }
  return false;
}

TEST(FaultTarget, ParsesDevicesAxesJointsAndChannels) {
  auto t = parse_target("force_plate.left");
  ASSERT_TRUE(t.target);
  EXPECT_EQ(t.target->device, TargetDevice::force_plate_left);
  EXPECT_FALSE(t.target->axis);

  t = parse_target("force_plate.right.fz");
  ASSERT_TRUE(t.target);
  EXPECT_EQ(t.target->device, TargetDevice::force_plate_right);
  EXPECT_EQ(t.target->axis, 2u);

  t = parse_target("walker");
  ASSERT_TRUE(t.target);
  EXPECT_EQ(t.target->device, TargetDevice::walker);
  t = parse_target("walker.left.z");
  ASSERT_TRUE(t.target);
  EXPECT_EQ(t.target->device, TargetDevice::walker_left);
  EXPECT_EQ(t.target->axis, 2u);
  t = parse_target("walker.x");
  ASSERT_TRUE(t.target);
  EXPECT_EQ(t.target->device, TargetDevice::walker);
  EXPECT_EQ(t.target->axis, 0u);

  t = parse_target("joint_sensors.l_knee_fe");
  ASSERT_TRUE(t.target);
  EXPECT_EQ(t.target->axis, static_cast<std::size_t>(Joint::l_knee_fe));

  t = parse_target("stimulator.channel.12");
  ASSERT_TRUE(t.target);
  EXPECT_EQ(t.target->device, TargetDevice::stimulator);
  EXPECT_EQ(t.target->channel, 12);

  for (auto name : {"actuator", "control_loop", "estop_input", "stimulator"}) {
    EXPECT_TRUE(parse_target(name).target) << name;
  }
}

TEST(FaultTarget, RejectsWithAMessageNamingWhatIsWrong) {
  auto t = parse_target("force_plate.middle");
  EXPECT_FALSE(t.target);
  EXPECT_NE(t.error.find("force_plate.middle"), std::string::npos) << t.error;

  t = parse_target("force_plate.left.fw");
  EXPECT_FALSE(t.target);
  EXPECT_NE(t.error.find("'fw' is not an axis"), std::string::npos) << t.error;
  EXPECT_NE(t.error.find("fz"), std::string::npos) << t.error;

  t = parse_target("stimulator.channel.x");
  EXPECT_FALSE(t.target);
  EXPECT_NE(t.error.find("whole number"), std::string::npos) << t.error;
  EXPECT_FALSE(parse_target("stimulator.channel.-1").target);
  EXPECT_FALSE(parse_target("stimulator.3").target);
  EXPECT_FALSE(parse_target("actuator.left").target);
  EXPECT_FALSE(parse_target("walkers").target);
  EXPECT_FALSE(parse_target("").target);
}

TEST(FaultMode, EveryModeNameRoundTrips) {
  for (auto name : {"off", "stuck", "noise", "drift", "offset", "nan", "out_of_range", "delay",
                    "drop", "channel_failure", "status_error", "readback_mismatch", "link_lost", "fault",
                    "stuck_pulling", "stall", "press"}) {
    const auto m = parse_mode(name);
    ASSERT_TRUE(m) << name;
    EXPECT_EQ(to_string(*m), name);
  }
  EXPECT_FALSE(parse_mode("frozen"));
}

TEST(FaultRules, ATargetAcceptsOnlyItsModes) {
  EXPECT_TRUE(check_spec(spec("force_plate.left", Mode::stuck)).empty());
  const auto p = check_spec(spec("force_plate.left", Mode::stall));
  ASSERT_TRUE(names(p, "mode"));
  EXPECT_NE(p.front().rule.find("off | stuck"), std::string::npos) << p.front().rule;
  EXPECT_TRUE(names(check_spec(spec("stimulator", Mode::stuck)), "mode"));
  EXPECT_TRUE(names(check_spec(spec("actuator", Mode::press)), "mode"));
  EXPECT_TRUE(names(check_spec(spec("control_loop", Mode::off)), "mode"));
  // The handles share one sample: losing samples is the whole walker's mode.
  EXPECT_TRUE(names(check_spec(spec("walker.left", Mode::off)), "mode"));
  EXPECT_TRUE(check_spec(spec("walker", Mode::off)).empty());
}

TEST(FaultRules, ParametersAreRequiredAllowedOrRefusedByMode) {
  EXPECT_TRUE(names(check_spec(spec("walker", Mode::noise)), "magnitude"));  // needs sigma
  FaultSpec s = spec("walker", Mode::noise);
  s.magnitude = -1.0;
  EXPECT_TRUE(names(check_spec(s), "magnitude"));
  s.magnitude = 5.0;
  EXPECT_TRUE(check_spec(s).empty());
  s.rate = 0.5;  // noise takes no rate
  EXPECT_TRUE(names(check_spec(s), "rate"));

  s = spec("force_plate.left", Mode::off);
  s.magnitude = 3.0;
  EXPECT_TRUE(names(check_spec(s), "magnitude"));

  s = spec("force_plate.left", Mode::drop);
  EXPECT_TRUE(names(check_spec(s), "rate"));
  s.rate = 1.5;
  EXPECT_TRUE(names(check_spec(s), "rate"));
  s.rate = 0.3;
  EXPECT_TRUE(check_spec(s).empty());

  s = spec("force_plate.left.fz", Mode::delay);  // whole-sample mode with an axis
  s.magnitude = 0.2;
  EXPECT_TRUE(names(check_spec(s), "fault"));

  s = spec("control_loop", Mode::stall);
  EXPECT_TRUE(names(check_spec(s), "duration_s"));
  s.duration = from_ms(300);
  EXPECT_TRUE(check_spec(s).empty());

  s = spec("stimulator", Mode::channel_failure);
  EXPECT_TRUE(names(check_spec(s), "fault"));
  EXPECT_TRUE(check_spec(spec("stimulator.channel.1", Mode::channel_failure)).empty());
  // A link is lost for the whole stimulator, never for one channel.
  EXPECT_TRUE(names(check_spec(spec("stimulator.channel.1", Mode::link_lost)), "fault"));
  EXPECT_TRUE(check_spec(spec("stimulator", Mode::link_lost)).empty());

  s = spec("actuator", Mode::stuck_pulling);
  EXPECT_TRUE(names(check_spec(s), "magnitude"));
  s.magnitude = 40.0;
  s.direction = PullDirection::ba;
  EXPECT_TRUE(check_spec(s).empty());
  s = spec("actuator", Mode::fault);
  s.direction = PullDirection::ba;
  EXPECT_TRUE(names(check_spec(s), "direction"));

  s = spec("force_plate.left", Mode::offset);
  s.magnitude = 0.0;
  EXPECT_TRUE(names(check_spec(s), "magnitude"));
  s.duration = 0;
  EXPECT_TRUE(names(check_spec(s), "duration_s"));
}

// subject_engine (issue 13): the 3-D subject's engine state is corrupted once, so it takes
// nan only, and no rate, duration or magnitude.
TEST(FaultSpec, SubjectEngineTakesNanOnceAndNothingElse) {
  const ParsedTarget t = parse_target("subject_engine");
  ASSERT_TRUE(t.target) << t.error;
  EXPECT_EQ(t.target->device, TargetDevice::subject_engine);
  EXPECT_FALSE(is_sensor(TargetDevice::subject_engine));
  EXPECT_FALSE(parse_target("subject_engine.qvel").target);
  EXPECT_EQ(allowed_modes(TargetDevice::subject_engine), "nan");

  EXPECT_TRUE(check_spec(spec("subject_engine", Mode::nan)).empty());
  EXPECT_TRUE(names(check_spec(spec("subject_engine", Mode::off)), "mode"));
  FaultSpec s = spec("subject_engine", Mode::nan);
  s.rate = 0.5;
  EXPECT_TRUE(names(check_spec(s), "rate"));
  s = spec("subject_engine", Mode::nan);
  s.duration = from_seconds(1.0);
  EXPECT_TRUE(names(check_spec(s), "duration_s"));
  s = spec("subject_engine", Mode::nan);
  s.magnitude = 1.0;
  EXPECT_TRUE(names(check_spec(s), "magnitude"));
}

TEST(FaultSpec, ActiveFromOnsetForItsDurationOrToTheEnd) {
  FaultSpec s = spec("walker", Mode::off);
  EXPECT_FALSE(s.active_at(from_seconds(0.99)));
  EXPECT_TRUE(s.active_at(from_seconds(1.0)));
  EXPECT_TRUE(s.active_at(from_seconds(1e6)));
  s.duration = from_ms(500);
  EXPECT_TRUE(s.active_at(from_seconds(1.49)));
  EXPECT_FALSE(s.active_at(from_seconds(1.5)));
}

}  // namespace
}  // namespace stance::sim::faults
