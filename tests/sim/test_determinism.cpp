// Same seed -> the same trace, bit for bit; a different seed -> a different one; and reading
// the sensors more or less often never changes the physics (separate random streams).
#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "sim/coronal.hpp"
#include "sim/sagittal.hpp"
#include "sim/world.hpp"
#include "tests/sim/sim_test_support.hpp"

namespace stance::sim {
namespace {

using test::baseline;
using test::subject;

struct Trace {
  std::vector<ForcePlateSample> plates;
  std::vector<WalkerSample> walker;
  std::vector<JointSample> joints;
  std::vector<Vec3> com;
};

bool same_bits(const void* a, const void* b, std::size_t n) { return std::memcmp(a, b, n) == 0; }

Trace run(std::uint64_t seed, bool read_sensors = true) {
  const config::Profile p = subject("S1");
  SimOptions o;
  o.seed = seed;
  World w(p, o);
  const auto stim = baseline(p);
  w.apply_stimulation(stim);
  w.begin_rise(0, from_seconds(3.0));
  Trace t;
  while (w.now() < from_seconds(15.0)) {
    w.advance_to(w.now() + from_ms(10));
    w.apply_stimulation(stim);
    if (w.now() == from_seconds(8.0)) w.start_pull(test::pull(PullDirection::ri, 3.0, p));
    if (read_sensors) {
      t.plates.push_back(w.plates());
      t.walker.push_back(w.walker());
      t.joints.push_back(w.joints());
    }
    t.com.push_back(w.truth().com_m);
  }
  return t;
}

TEST(SimDeterminism, SameSeedGivesTheSameTraceBitForBit) {
  const Trace a = run(7), b = run(7);
  ASSERT_EQ(a.plates.size(), b.plates.size());
  for (std::size_t i = 0; i < a.plates.size(); ++i) {
    ASSERT_TRUE(same_bits(&a.plates[i].left.wrench, &b.plates[i].left.wrench, sizeof(Wrench)));
    ASSERT_TRUE(same_bits(&a.plates[i].right.wrench, &b.plates[i].right.wrench, sizeof(Wrench)));
    ASSERT_TRUE(same_bits(&a.walker[i].left, &b.walker[i].left, sizeof(Vec3)));
    ASSERT_TRUE(same_bits(a.joints[i].angle.data(), b.joints[i].angle.data(),
                          sizeof(double) * kJointCount));
    ASSERT_TRUE(same_bits(&a.com[i], &b.com[i], sizeof(Vec3)));
  }
}

TEST(SimDeterminism, DifferentSeedsGiveDifferentTraces) {
  const Trace a = run(7), b = run(8);
  std::size_t plate_differences = 0, com_differences = 0;
  for (std::size_t i = 0; i < a.plates.size(); ++i) {
    if (!same_bits(&a.plates[i].left.wrench, &b.plates[i].left.wrench, sizeof(Wrench))) {
      ++plate_differences;
    }
    if (!same_bits(&a.com[i], &b.com[i], sizeof(Vec3))) ++com_differences;
  }
  EXPECT_GT(plate_differences, a.plates.size() / 2) << "sensor noise must depend on the seed";
  EXPECT_GT(com_differences, a.com.size() / 2) << "postural noise must depend on the seed";
}

TEST(SimDeterminism, ReadingTheSensorsDoesNotChangeThePhysics) {
  const Trace read = run(7, true), unread = run(7, false);
  ASSERT_EQ(read.com.size(), unread.com.size());
  for (std::size_t i = 0; i < read.com.size(); ++i) {
    ASSERT_TRUE(same_bits(&read.com[i], &unread.com[i], sizeof(Vec3))) << "at sample " << i;
  }
}

// The models memoise their trigonometry and the coronal linkage per angle (sim/README.md
// "Speed"). A model asked in any order must give the bits a model that has never been asked
// anything gives: the same angle again, a neighbour, -0.0 next to 0.0, back and forth.
constexpr double kAngles[] = {0.01, 0.01, -0.0, 0.0, 0.0, 0.02, 0.01, 0.0100000000000001, -0.03,
                              0.01, 1e-4, 0.0};

template <typename T>
bool same_value(const T& a, const T& b) {
  return same_bits(&a, &b, sizeof(T));
}

TEST(SimDeterminism, MemoisedCoronalLinkageGivesTheBitsOfAFreshModel) {
  const Anthropometry a = anthropometry_from(68.6, 1.676);
  const CoronalModel asked(a, 0.11, -0.11, 0.09);
  CoronalLoads loads;
  loads.hip_abd_l = 3.0;
  loads.hip_abd_r = -2.0;
  loads.shoulder_force = {4.0, 20.0};
  loads.waist_force = {-6.0, 0.0};
  for (double sway : kAngles) {
    const CoronalState st{sway, 0.2};
    const auto fresh = [&] { return CoronalModel(a, 0.11, -0.11, 0.09); };
    EXPECT_TRUE(same_value(asked.pose(sway), fresh().pose(sway))) << "pose at " << sway;
    const CoronalResult r = asked.evaluate(st, loads), rf = fresh().evaluate(st, loads);
    EXPECT_TRUE(same_value(r, rf)) << "dynamics at " << sway;
    EXPECT_TRUE(same_value(asked.hip_abduction(st), fresh().hip_abduction(st))) << sway;
    EXPECT_TRUE(same_value(asked.com_jacobian(sway), fresh().com_jacobian(sway))) << sway;
    EXPECT_TRUE(same_value(asked.shoulder_jacobian(sway), fresh().shoulder_jacobian(sway)))
        << sway;
    EXPECT_TRUE(same_value(asked.moving_com(st), fresh().moving_com(st))) << sway;
  }
  // -0.0 and 0.0 are different keys: the memo must not hand one's pose out for the other.
  EXPECT_FALSE(same_value(-0.0, 0.0));
}

TEST(SimDeterminism, MemoisedSagittalTrigGivesTheBitsOfAFreshModel) {
  const Anthropometry a = anthropometry_from(68.6, 1.676);
  const SagittalModel asked(a, 0.09);
  SagittalLoads loads;
  loads.ankle_torque = -20.0;
  loads.hip_torque = 5.0;
  loads.shoulder_force = {8.0, 30.0};
  loads.waist_force = {-12.0, 0.0};
  for (double leg : kAngles) {
    for (double hat : {leg, 0.02, -0.0}) {
      const SagittalState st{leg, hat, 0.1, -0.3};
      const auto fresh = [&] { return SagittalModel(a, 0.09); };
      const SagittalAccel acc = asked.accelerations(st, loads);
      EXPECT_TRUE(same_value(acc, fresh().accelerations(st, loads))) << leg << " " << hat;
      EXPECT_TRUE(same_value(asked.momentum_rate(st, acc), fresh().momentum_rate(st, acc)));
      EXPECT_TRUE(same_value(asked.moving_com(st), fresh().moving_com(st)));
      EXPECT_TRUE(same_value(asked.moving_com_velocity(st), fresh().moving_com_velocity(st)));
      EXPECT_TRUE(same_value(asked.shoulder(st), fresh().shoulder(st)));
      const double e = asked.energy(st);
      EXPECT_TRUE(same_value(e, fresh().energy(st)));
    }
  }
}

}  // namespace
}  // namespace stance::sim
