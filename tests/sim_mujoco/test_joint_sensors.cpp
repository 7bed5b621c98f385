// The simulated joint sensors' [joint_sensors] delay on both rungs: a sensor with delay d
// reads at t what an undelayed one read at t - d (noise off), and the 9 angles of the 3-D
// model follow design.md's signs (extension, plantarflexion, abduction positive).
#include <gtest/gtest.h>

#include <cmath>

#include "sim/make_subject.hpp"
#include "tests/sim/sim_test_support.hpp"

namespace stance::sim::test {
namespace {

class JointSensorDelayOnBothRungs : public ::testing::TestWithParam<SubjectModel> {};

TEST_P(JointSensorDelayOnBothRungs, ADelayedSensorReadsWhatAnUndelayedOneReadEarlier) {
  config::Profile prompt = subject("S1");
  config::Profile delayed = prompt;
  delayed.joint_sensors.delay_s = 0.05;
  SimOptions o = quiet_options();
  o.model = GetParam();
  auto a = make_subject(prompt, o);
  auto b = make_subject(delayed, o);
  const auto stim = baseline(prompt);
  for (Subject* s : {a.get(), b.get()}) {
    s->apply_stimulation(stim);
    s->begin_rise(0, from_seconds(3.0));
  }
  // Standing, then a pull so that the joints move; compare every 10 ms.
  std::vector<JointSample> early;
  bool pulled = false;
  for (Nanos t = from_seconds(5.0); t <= from_seconds(7.0); t += from_ms(10)) {
    for (Subject* s : {a.get(), b.get()}) {
      s->advance_to(t);
      s->apply_stimulation(stim);
    }
    if (!pulled && t >= from_seconds(5.5)) {
      ASSERT_TRUE(a->start_pull(pull(PullDirection::fo, 3.0, prompt)));
      ASSERT_TRUE(b->start_pull(pull(PullDirection::fo, 3.0, prompt)));
      pulled = true;
    }
    early.push_back(a->joints());
    const JointSample late = b->joints();
    if (early.size() > 5) {
      const JointSample& then = early[early.size() - 6];  // 50 ms ago
      for (std::size_t j = 0; j < kJointCount; ++j) {
        EXPECT_NEAR(late.angle[j], then.angle[j], 1e-12) << "joint " << j << " at " << t;
        EXPECT_NEAR(late.velocity[j], then.velocity[j], 1e-12) << "joint " << j << " at " << t;
      }
    }
  }
  // The pull moved the ankles: the comparison above was not of constants.
  EXPECT_GT(std::abs(early.back().angle[1] - early[40].angle[1]), 1e-4);
}

INSTANTIATE_TEST_SUITE_P(Rungs, JointSensorDelayOnBothRungs,
                         ::testing::Values(SubjectModel::two_plane, SubjectModel::three_d),
                         [](const ::testing::TestParamInfo<SubjectModel>& param_info) {
                           return param_info.param == SubjectModel::two_plane ? "two_plane" : "three_d";
                         });

}  // namespace
}  // namespace stance::sim::test
