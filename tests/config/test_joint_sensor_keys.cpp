// The [joint_sensors] table (issue 13): the simulated joint sensors' noise and delay. Absent,
// the defaults rung 1 always used; each key parses; out-of-range and unknown keys are refused
// naming the key, the value and the rule.
#include <gtest/gtest.h>

#include "config_fixture.hpp"

namespace stance::config::testing {
namespace {

Profile load_text(const std::string& profile_text) {
  TempConfig dir("_js");
  const SiteLimits limits = load_limits(dir.write("limits.toml", kTestLimits));
  return load_profile(dir.write("subjects/T1.toml", profile_text), limits);
}

TEST(JointSensorKeys, AbsentTableKeepsTheDefaults) {
  const Profile p = load_text(kValidProfile);
  EXPECT_EQ(p.joint_sensors, JointSensorModel{});
  EXPECT_EQ(p.joint_sensors.noise_rad, 0.0035);
  EXPECT_EQ(p.joint_sensors.noise_rad_s, 0.0175);
  EXPECT_EQ(p.joint_sensors.delay_s, 0.0);
}

TEST(JointSensorKeys, EachKeyParses) {
  const Profile p = load_text(kValidProfile +
                              "[joint_sensors]\nnoise_rad = 0.01\nnoise_rad_s = 0.05\ndelay_s = 0.03\n");
  EXPECT_EQ(p.joint_sensors.noise_rad, 0.01);
  EXPECT_EQ(p.joint_sensors.noise_rad_s, 0.05);
  EXPECT_EQ(p.joint_sensors.delay_s, 0.03);
}

TEST(JointSensorKeys, OutOfRangeAndUnknownKeysAreRefusedNamingThem) {
  EXPECT_TRUE(HasProblem(problems_loading(kValidProfile + "[joint_sensors]\ndelay_s = 0.5\n"),
                         "joint_sensors.delay_s", "0.5", "must be in [0, 0.2]"));
  EXPECT_TRUE(HasProblem(problems_loading(kValidProfile + "[joint_sensors]\nnoise_rad = -0.1\n"),
                         "joint_sensors.noise_rad", "-0.1", "must be in [0, 0.1]"));
  EXPECT_TRUE(HasProblem(problems_loading(kValidProfile + "[joint_sensors]\ndelay_ms = 20\n"),
                         "joint_sensors.delay_ms", "20", "unknown key"));
}

}  // namespace
}  // namespace stance::config::testing
