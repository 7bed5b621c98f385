// Issue 13 "It must show", statics: standing still, the plates plus the walker's vertical
// support carry body weight within 0.5 %, and the plates' CoP is where the moment balance puts
// it within 1 mm. These hold only if the plates' wrenches are right, so they check the weld
// reading (sim/mujoco/foot_wrench.hpp: MuJoCo 2.2.2's own weld moments are twice the truth).
#include <gtest/gtest.h>

#include <mujoco/mujoco.h>

#include <array>
#include <cmath>
#include <vector>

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

TEST(MujocoStatics, WithTheWalkerUnloadedTheCopIsTheCentreOfMassProjectionUpToItsDynamics) {
  // No walker and no stimulation: the subject is released at rest in the reference posture
  // and starts to fall. Nothing but the plates acts on it besides gravity, so the plates' CoP
  // is the centre of mass's ground projection, shifted by what the whole body's angular
  // momentum about its centre of mass and the horizontal ground force require (zero at
  // rest): p_x = c_x - (dH_y/dt + c_z F_x) / F_z, p_y = c_y + (dH_x/dt - c_z F_y) / F_z.
  // Checked over the first 300 ms of the fall, against dH/dt from the engine's own momentum.
  const config::Profile p = subject("S1");
  SimOptions o = quiet_options();
  o.walker = false;
  MujocoSubject s(p, o);
  s.apply_stimulation(no_stimulation(p));
  s.begin_rise(0, from_seconds(3.0));
  s.advance_to(from_seconds(3.0));
  ASSERT_EQ(s.truth().phase, SubjectPhase::standing);
  const Nanos dt = s.physics_step();
  std::vector<std::array<double, 3>> h{angular_momentum(s)};  // h[k]: state after k steps
  struct Reading {
    Vec2 cop;
    Vec3 com, force;
  };
  std::vector<Reading> r;  // r[k]: the wrench of state k, read after step k+1
  double largest_shift = 0.0;
  for (int k = 0; k < 300 && !s.truth().fallen; ++k) {
    s.advance_to(s.now() + dt);
    const ForcePlateSample plates = s.plates();
    const Wrench& l = plates.left.wrench;
    const Wrench& rr = plates.right.wrench;
    r.push_back({cop_from_plates(plates, p.plates), s.truth().com_m,
                 {l.fx + rr.fx, l.fy + rr.fy, l.fz + rr.fz}});
    h.push_back(angular_momentum(s));
  }
  ASSERT_GT(r.size(), 200u);
  const double step_s = to_seconds(dt);
  for (std::size_t k = 1; k + 1 < r.size(); ++k) {
    const double dhx = (h[k + 1][0] - h[k - 1][0]) / (2.0 * step_s);
    const double dhy = (h[k + 1][1] - h[k - 1][1]) / (2.0 * step_s);
    const Reading& x = r[k];
    const double px = x.com.x - (dhy + x.com.z * x.force.x) / x.force.z;
    const double py = x.com.y + (dhx - x.com.z * x.force.y) / x.force.z;
    EXPECT_NEAR(x.cop.x, px, 2e-3) << "step " << k;
    EXPECT_NEAR(x.cop.y, py, 2e-3) << "step " << k;
    largest_shift = std::max(largest_shift, std::abs(x.cop.x - x.com.x));
  }
  // The dynamics term is not negligible here (the check is not met by CoP = CoM alone).
  EXPECT_GT(largest_shift, 0.005);
}

}  // namespace
}  // namespace stance::sim::test
