// The baseline-only standing check and the strength calibration built on it (issue 12 §4).
#include <gtest/gtest.h>

#include "config/load.hpp"
#include "design/calibrate/baseline_calibration.hpp"
#include "design/calibrate/baseline_standing.hpp"

namespace stance::design {
namespace {

config::Profile load(const std::string& name) { return config::load_profile_by_name(name); }

// S2 with seed 000 Table I's strengths, as it was before its baseline calibration (S2.toml's
// header): the case the calibration exists for.
config::Profile s2_uncalibrated() { return with_group_scale(load("S2"), {"gs"}, 1.0); }

BaselineStandingOptions quick() {
  BaselineStandingOptions o;
  o.seeds = {101};
  return o;
}

TEST(BaselineStanding, S1StandsErectOnItsBaseline) {
  const auto r = check_baseline_standing(load("S1"), {"erect"}, quick());
  ASSERT_EQ(r.size(), 1u);
  EXPECT_TRUE(r[0].passed) << r[0].why;
  EXPECT_FALSE(r[0].fell);
  EXPECT_LE(r[0].cop_error_mm, 10.0);
  EXPECT_GT(r[0].walker_fraction_bw, 0.0);
}

TEST(BaselineStanding, OneRunPerPostureAndSeedAndUnknownPosturesAreRefused) {
  BaselineStandingOptions o = quick();
  o.seeds = {101, 102};
  const auto r = check_baseline_standing(load("S1"), {"erect", "forward"}, o);
  ASSERT_EQ(r.size(), 4u);
  EXPECT_EQ(r[0].posture, "erect");
  EXPECT_EQ(r[1].seed, 102u);
  EXPECT_EQ(r[3].posture, "forward");
  EXPECT_THROW(check_baseline_standing(load("S1"), {"sideways"}, o), std::invalid_argument);
}

TEST(BaselineStanding, AFallIsAFailureThatSaysSo) {
  // Uncalibrated, the simulated S2's leaning baselines (GS 65 us of 85 through a tibial-nerve
  // cuff) throw it backwards at the first lean.
  const auto r = check_baseline_standing(s2_uncalibrated(), {"forward"}, quick());
  ASSERT_EQ(r.size(), 1u);
  EXPECT_FALSE(r[0].passed);
  EXPECT_TRUE(r[0].fell);
  EXPECT_EQ(r[0].why, "fell");
}

TEST(BaselineCalibration, GroupScaleTouchesOnlyThatGroupOnBothSides) {
  const config::Profile p = with_group_scale(load("S2"), {"gs", "sm"}, 0.8);
  for (const config::Muscle& m : p.muscles) {
    const std::string g = group_of(m.name);
    EXPECT_DOUBLE_EQ(m.strength_scale, (g == "gs" || g == "sm") ? 0.8 : 1.0) << m.name;
  }
  EXPECT_EQ(group_of("l_gx_2"), "gx");
  EXPECT_EQ(group_of("r_gs"), "gs");
  EXPECT_THROW(group_of("gs"), std::invalid_argument);
}

TEST(BaselineCalibration, TheShippedS2StandsInEveryPostureOnItsBaseline) {
  // What the calibration froze into S2.toml (GS x 0.7) still holds.
  const auto r = check_baseline_standing(load("S2"), {}, quick());
  ASSERT_EQ(r.size(), 4u);
  for (const PostureStanding& p : r) EXPECT_TRUE(p.passed) << p.posture << ": " << p.why;
}

TEST(BaselineCalibration, AProfileThatAlreadyStandsIsLeftAlone) {
  CalibrationOptions o;
  o.standing = quick();
  const CalibrationResult r = calibrate_baseline(load("S1"), {"erect"}, o);
  EXPECT_FALSE(r.needed);
  EXPECT_TRUE(r.found);
  EXPECT_TRUE(r.groups.empty());
  EXPECT_EQ(r.evaluations, 1u);
}

TEST(BaselineCalibration, FindsTheGroupThatLetsS2LeanAndStopsAtTheScaleClosestToOne) {
  CalibrationOptions o;
  o.standing = quick();
  o.step = 0.1;
  o.groups = {"ta", "gs"};
  o.try_pairs = false;
  const CalibrationResult r = calibrate_baseline(s2_uncalibrated(), {"forward"}, o);
  ASSERT_TRUE(r.needed);
  ASSERT_TRUE(r.found);
  EXPECT_EQ(r.groups, std::vector<std::string>{"gs"});
  EXPECT_LT(r.scale, 1.0);
  EXPECT_TRUE(all_passed(r.after));
  EXPECT_FALSE(all_passed(r.before));
  // The scale just closer to 1 does not stand: it is the closest that does.
  const auto closer = check_baseline_standing(
      with_group_scale(s2_uncalibrated(), {"gs"}, r.scale + o.step), {"forward"}, o.standing);
  EXPECT_FALSE(all_passed(closer));
}

TEST(BaselineCalibration, NothingFoundWhenNoAllowedGroupHelps) {
  CalibrationOptions o;
  o.standing = quick();
  o.step = 0.25;
  o.groups = {"ta"};
  o.try_pairs = false;
  const CalibrationResult r = calibrate_baseline(s2_uncalibrated(), {"forward"}, o);
  EXPECT_FALSE(r.found);
  EXPECT_TRUE(r.after.empty());
  EXPECT_EQ(r.evaluations, 1u + 4u);  // scale 1, then 0.75, 1.25, 0.5, 1.5
}

}  // namespace
}  // namespace stance::design
