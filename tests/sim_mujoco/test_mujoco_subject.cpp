// The 3-D subject as a subject: it falls without help, seed 000's subject stands on maximal
// excitation with two-arm support, runs are bit-for-bit repeatable, bad profiles are refused
// naming the key, and engine trouble is a fault of the simulated subject, not a crash.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <vector>
#include <string>

#include "sim/sim_drivers.hpp"
#include "tests/sim_mujoco/mujoco_test_support.hpp"

namespace stance::sim::test {
namespace {

TEST(MujocoSubject, FallsWithNoStimulationAndNoWalker) {
  const config::Profile p = subject("S1");
  SimOptions o = quiet_options();
  o.walker = false;
  const auto s = standing_3d(p, no_stimulation(p), 8.0, o);
  EXPECT_TRUE(s->truth().fallen);
  EXPECT_LT(s->truth().fell_at, from_seconds(5.0));
  EXPECT_FALSE(s->truth().fall_reason.empty());
}

TEST(MujocoSubject, Seed000StandsOnMaximalExcitationWithTwoArmSupport) {
  // Seed 000 §II.F: the "maximal" constant excitation (the profile's baseline) with two-arm
  // support holds the subject up; 10 s of standing after the rise, with postural noise.
  const config::Profile p = subject("seed000");
  SimOptions o;
  o.seed = 1;
  const auto s = standing_3d(p, baseline(p), 13.0, o);
  EXPECT_FALSE(s->truth().fallen) << s->truth().fall_reason;
  EXPECT_EQ(s->truth().phase, SubjectPhase::standing);
  // The knees stay locked in extension (seed 000 §III.D: deviations < 2 deg).
  EXPECT_LT(std::abs(s->truth().knee_flexion_left_rad), 0.1);
}

TEST(MujocoSubject, SameSeedSameBitsAnotherSeedOtherBits) {
  const config::Profile p = subject("S1");
  SimOptions o;
  o.seed = 7;
  const auto a = standing_3d(p, baseline(p), 5.0, o);
  const auto b = standing_3d(p, baseline(p), 5.0, o);
  const ForcePlateSample pa = a->plates(), pb = b->plates();
  EXPECT_EQ(pa.left.wrench.my, pb.left.wrench.my);
  EXPECT_EQ(pa.right.wrench.fz, pb.right.wrench.fz);
  EXPECT_EQ(a->truth().com_m.x, b->truth().com_m.x);
  o.seed = 8;
  const auto c = standing_3d(p, baseline(p), 5.0, o);
  EXPECT_NE(c->truth().com_m.x, a->truth().com_m.x);
}

TEST(MujocoSubject, RefusesASubjectOutsideTheSegmentRegressionNamingTheKey) {
  config::Profile p = subject("S1");
  p.subject.mass_kg = 150.0;  // at 1.676 m: a body mass index of 53
  try {
    MujocoSubject s(p, quiet_options());
    FAIL() << "built a 3-D model for BMI 53";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("subject.mass_kg"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("53.4"), std::string::npos) << e.what();
  }
  p = subject("S1");
  p.subject.height_m = 2.3;
  EXPECT_THROW(MujocoSubject(p, quiet_options()), std::invalid_argument);
}

TEST(MujocoSubject, EngineTroubleIsASubjectFaultTheSensorsReport) {
  const config::Profile p = subject("S1");
  const auto s = standing_3d(p, baseline(p), 4.0);
  ASSERT_FALSE(s->engine_fault());
  auto* d = s->engine_data_for_fault_injection();
  d->qvel[0] = std::numeric_limits<double>::quiet_NaN();
  s->advance_to(s->now() + from_ms(10));
  ASSERT_TRUE(s->engine_fault());
  EXPECT_NE(s->engine_fault()->find("MuJoCo"), std::string::npos) << *s->engine_fault();
  EXPECT_TRUE(s->truth().fallen);
  EXPECT_EQ(s->truth().fall_reason.rfind("engine: ", 0), 0u) << s->truth().fall_reason;
  // Held by the harness: the subject keeps running (no crash, no NaN reaches a reading).
  s->advance_to(s->now() + from_seconds(1.0));
  EXPECT_TRUE(std::isfinite(s->truth().com_m.x));
  // Through the simulated drivers the fault is a sensor error naming the engine.
  SimForcePlates plates(*s);
  ASSERT_EQ(plates.configure(), drivers::IoResult::ok);
  ASSERT_EQ(plates.activate(), drivers::IoResult::ok);
  ForcePlateSample sample;
  EXPECT_EQ(plates.read(sample), drivers::IoResult::error);
  EXPECT_NE(plates.last_error().find("MuJoCo"), std::string::npos) << plates.last_error();
}

TEST(MujocoSubject, OneArmSupportHoldsTheWalkerAtThatShoulder) {
  // The arm model's force (half of it: the model lumps two arms) acts at one shoulder. The
  // plates' CoP obeys the whole body's moment balance about its centre of mass c with the
  // arm's force F_w at that shoulder s: (p - c) x F_g + (s - c) x F_w = dH/dt. Checked over
  // 200 ms after the rise with s at the supporting shoulder (within 2 mm), and shown to miss
  // with s at the shoulders' midpoint.
  const config::Profile p = subject("S1");
  for (const config::ArmSupport a : {config::ArmSupport::right_arm, config::ArmSupport::left_arm}) {
    SimOptions o = quiet_options();
    o.arm_support = a;
    const auto s = standing_3d(p, baseline(p), 3.0, o);
    ASSERT_EQ(s->truth().phase, SubjectPhase::standing) << s->truth().fall_reason;
    const mjModel* m = s->engine_model_ptr();
    const int hat = mj_name2id(m, mjOBJ_BODY, "hat");
    const double side = a == config::ArmSupport::left_arm ? 0.5 : -0.5;
    const double step_s = to_seconds(s->physics_step());
    std::vector<std::array<double, 3>> h{angular_momentum(*s)};
    struct Reading {
      Vec2 cop;
      Vec3 com, ground, arm, shoulder, midpoint;
    };
    std::vector<Reading> r;
    for (int k = 0; k < 200; ++k) {
      // The state the next step's forces act on: its kinematics, before the step.
      const double* x = s->engine_data()->xmat + 9 * hat;
      s->advance_to(s->now() + s->physics_step());
      const Truth& t = s->truth();
      const ForcePlateSample pl = s->plates();
      const Wrench& wl = pl.left.wrench;
      const Wrench& wr = pl.right.wrench;
      const double o_len = side * s->segments().shoulder_separation;
      const Vec3 mid = t.shoulder_m;
      r.push_back({cop_from_plates(pl, p.plates), t.com_m,
                   {wl.fx + wr.fx, wl.fy + wr.fy, wl.fz + wr.fz}, t.walker_force_n,
                   {mid.x + x[1] * o_len, mid.y + x[4] * o_len, mid.z + x[7] * o_len}, mid});
      h.push_back(angular_momentum(*s));
    }
    double worst_at_shoulder = 0.0, worst_at_midpoint = 0.0;
    for (std::size_t k = 1; k + 1 < r.size(); ++k) {
      const double dhx = (h[k + 1][0] - h[k - 1][0]) / (2.0 * step_s);
      const Reading& x = r[k];
      const auto predicted_y = [&](const Vec3& at) {
        const double arm_x = (at.y - x.com.y) * x.arm.z - (at.z - x.com.z) * x.arm.y;
        return x.com.y + (dhx - x.com.z * x.ground.y - arm_x) / x.ground.z;
      };
      worst_at_shoulder = std::max(worst_at_shoulder, std::abs(x.cop.y - predicted_y(x.shoulder)));
      worst_at_midpoint = std::max(worst_at_midpoint, std::abs(x.cop.y - predicted_y(x.midpoint)));
    }
    EXPECT_LT(worst_at_shoulder, 2e-3) << config::to_string(a);
    EXPECT_GT(worst_at_midpoint, 3e-3) << config::to_string(a);
  }
}

TEST(TwoPlaneSubject, RefusesOneArmSupportNamingTheModelItNeeds) {
  SimOptions o = quiet_options();
  o.arm_support = config::ArmSupport::right_arm;
  try {
    World w(subject("S1"), o);
    FAIL() << "the two-plane model accepted one-arm support";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("--model 3d"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace stance::sim::test
