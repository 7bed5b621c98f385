// Issue 14's profile keys: [control] mode and blend_s, and [[muscle]] joint_min_us. Absent,
// the CoP controller, a 0.5 s blend and joint floors at p_norm; each parses; bad values are
// refused naming the key, the value and the rule.
#include <gtest/gtest.h>

#include "config_fixture.hpp"

namespace stance::config::testing {
namespace {

Profile load_text(const std::string& profile_text) {
  TempConfig dir("_mode");
  const SiteLimits limits = load_limits(dir.write("limits.toml", kTestLimits));
  return load_profile(dir.write("subjects/T1.toml", profile_text), limits);
}

std::string with_control(const std::string& keys) {
  return replaced(kValidProfile, "rate_hz = 100", "rate_hz = 100\n" + keys);
}

TEST(ControlModeKeys, AbsentKeysKeepTheCopControllerAndTheDefaults) {
  const Profile p = load_text(kValidProfile);
  EXPECT_EQ(p.control.mode, ControllerMode::cop);
  EXPECT_EQ(p.control.blend_s, 0.5);
  for (const Muscle& m : p.muscles) {
    EXPECT_FALSE(m.joint_min_us.has_value()) << m.name;
    EXPECT_EQ(m.joint_floor_us(), m.p_norm_us) << m.name;
  }
}

TEST(ControlModeKeys, EachKeyParses) {
  const Profile p = load_text(replaced(with_control("mode = \"joint\"\nblend_s = 1.25"),
                                       "p_norm_us = 7\n", "p_norm_us = 7\njoint_min_us = 3\n"));
  EXPECT_EQ(p.control.mode, ControllerMode::joint);
  EXPECT_EQ(p.control.blend_s, 1.25);
  ASSERT_NE(p.find_muscle("l_am"), nullptr);
  EXPECT_EQ(p.find_muscle("l_am")->joint_min_us, 3);
  EXPECT_EQ(p.find_muscle("l_am")->joint_floor_us(), 3);
  EXPECT_EQ(p.find_muscle("r_gs")->joint_floor_us(), 0);
}

TEST(ControlModeKeys, BadValuesAreRefusedNamingTheKey) {
  EXPECT_TRUE(HasProblem(problems_loading(with_control("mode = \"ann\"")), "control.mode",
                         "\"ann\"", "must be \"cop\" or \"joint\""));
  EXPECT_TRUE(HasProblem(problems_loading(with_control("blend_s = 0")), "control.blend_s", "0",
                         "must be > 0 and <= 10 s"));
  EXPECT_TRUE(HasProblem(problems_loading(with_control("blend_s = 11")), "control.blend_s", "11",
                         "must be > 0 and <= 10 s"));
  EXPECT_TRUE(HasProblem(
      problems_loading(replaced(kValidProfile, "p_norm_us = 7\n", "p_norm_us = 7\njoint_min_us = 8\n")),
      "muscle[l_am].joint_min_us", "8", "must be in [0, p_norm_us = 7]"));
  EXPECT_TRUE(HasProblem(
      problems_loading(replaced(kValidProfile, "p_norm_us = 7\n", "p_norm_us = 7\njoint_min_us = -1\n")),
      "muscle[l_am].joint_min_us", "-1", "must be in [0, p_norm_us = 7]"));
}

}  // namespace
}  // namespace stance::config::testing
