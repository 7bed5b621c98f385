// Issue 13 "It must show", statics: standing still, the plates plus the walker's vertical
// support carry body weight within 0.5 %, and the plates' CoP is where the moment balance puts
// it within 1 mm. These hold only if the plates' wrenches are right, so they check the weld
// reading (sim/mujoco/foot_wrench.hpp: MuJoCo 2.2.2's own weld moments are twice the truth).
#include <gtest/gtest.h>

#include <cmath>

#include "tests/sim_mujoco/mujoco_test_support.hpp"

namespace stance::sim::test {
namespace {

struct StillStanding : ::testing::Test {
  config::Profile p = subject("S1");
  // S1 on its erect baseline, open loop, settled for 12 s after a 3 s rise.
  std::unique_ptr<MujocoSubject> s = standing_3d(p, baseline(p), 15.0);
};

TEST_F(StillStanding, IsStandingAndNearlyAtRest) {
  ASSERT_EQ(s->truth().phase, SubjectPhase::standing) << s->truth().fall_reason;
  const Vec3 before = s->truth().com_m;
  s->advance_to(s->now() + from_ms(100));
  const Vec3 after = s->truth().com_m;
  // Under 1 mm/s: the balance below is static to well within its bounds.
  EXPECT_LT(std::hypot(after.x - before.x, after.y - before.y), 1e-4);
}

TEST_F(StillStanding, PlatesAndWalkerCarryBodyWeight) {
  const ForcePlateSample plates = s->plates();
  const WalkerSample walker = s->walker();
  const double carried = plates.left.wrench.fz + plates.right.wrench.fz + walker.total().z;
  const double weight = p.subject.weight_n();
  EXPECT_NEAR(carried, weight, 0.005 * weight);
  // The walker carries its steady support (5 % BW), the plates the rest.
  EXPECT_NEAR(walker.total().z, 0.05 * weight, 1.0);
}

TEST_F(StillStanding, PlateCopIsWhereTheMomentBalancePutsIt) {
  const ForcePlateSample plates = s->plates();
  const Vec2 cop = cop_from_plates(plates, p.plates);
  // Static balance of the whole body about the floor origin: gravity at the centre of mass,
  // the walker's force at the shoulders, the plates' vertical load at the CoP.
  const Truth& t = s->truth();
  const Vec3 f = t.walker_force_n, r = t.shoulder_m, c = t.com_m;
  const double w = p.subject.weight_n();
  const double fz = plates.left.wrench.fz + plates.right.wrench.fz;
  const double x = (c.x * w + r.z * f.x - r.x * f.z) / fz;
  const double y = (c.y * w + r.z * f.y - r.y * f.z) / fz;
  EXPECT_NEAR(cop.x, x, 1e-3);
  EXPECT_NEAR(cop.y, y, 1e-3);
  // A walker force that moves the CoP by centimetres is part of this balance, so the check is
  // not trivially met by a CoP at the centre of mass.
  EXPECT_GT(std::abs(x - c.x), 0.01);
}

}  // namespace
}  // namespace stance::sim::test
