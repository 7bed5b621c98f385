// control/muscle_allocation: the strength table the controller builds from the profile and the
// per-tick inverse from desired joint moments to PWs within each muscle's band.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "control/muscle_allocation.hpp"
#include "joint_test_profiles.hpp"

namespace stance::control {
namespace {

using testing::joint_muscle;
using testing::muscle_index;
using testing::seed002_subject_profile;

JointMask all_active() {
  JointMask m{};
  m.fill(true);
  return m;
}

JointMask only(Joint j) {
  JointMask m{};
  m[joint_index(j)] = true;
  return m;
}

// Recomputed from the excitations, independently of Allocation::achieved_nm.
JointVector moments_of(const MuscleAllocation& a, const std::vector<double>& excitation) {
  JointVector m{};
  for (std::size_t i = 0; i < excitation.size(); ++i) {
    for (std::size_t k = 0; k < kJointCount; ++k) {
      m[k] += excitation[i] * a.muscles()[i].moment_per_excitation_nm[k];
    }
  }
  return m;
}

TEST(MuscleAllocation, StrengthIsTheGroupsPeakTimesElectrodeShareOverItsElectrodes) {
  config::Muscle lg = joint_muscle("r_gs", 1, 0);  // intramuscular: one head, 12 % (Ward 2009)
  config::Muscle cuff = joint_muscle("l_gs", 2, 0, config::Electrode::nerve_cuff);
  config::Muscle gx1 = joint_muscle("l_gx_1", 3, 0), gx2 = joint_muscle("l_gx_2", 4, 0);
  config::Muscle tf = joint_muscle("r_tf", 5, 0), ql = joint_muscle("r_ql", 6, 0);
  config::Muscle le = joint_muscle("l_le", 7, 0);
  le.strength_scale = 0.5;
  const MuscleAllocation a({lg, cuff, gx1, gx2, tf, ql, le}, {});
  const auto& m = a.muscles();
  EXPECT_DOUBLE_EQ(m[0].moment_per_excitation_nm[joint_index(Joint::r_ankle_pf)], 55.0 * 0.12);
  EXPECT_DOUBLE_EQ(m[0].moment_per_excitation_nm[joint_index(Joint::r_knee_fe)], -11.0 * 0.12);
  EXPECT_DOUBLE_EQ(m[1].moment_per_excitation_nm[joint_index(Joint::l_ankle_pf)], 55.0);
  EXPECT_EQ(m[1].moment_per_excitation_nm[joint_index(Joint::r_ankle_pf)], 0.0);
  EXPECT_DOUBLE_EQ(m[2].moment_per_excitation_nm[joint_index(Joint::l_hip_fe)], 28.0 / 2);
  EXPECT_DOUBLE_EQ(m[3].moment_per_excitation_nm[joint_index(Joint::l_hip_fe)], 28.0 / 2);
  EXPECT_DOUBLE_EQ(m[6].moment_per_excitation_nm[joint_index(Joint::trunk_pitch)], 35.0 * 0.5);
  EXPECT_EQ(m[0].primary, Joint::r_ankle_pf);
  EXPECT_EQ(m[4].primary, Joint::r_hip_fe);  // TF: hip -10 and abduction +10, the first listed
  EXPECT_FALSE(m[5].primary.has_value());    // QL: lateral bend is not a feedback DOF
  EXPECT_DOUBLE_EQ(a.capacity_nm(Joint::l_hip_fe, true), 28.0);
}

// The one-pass inverse compensates side effects exactly only if every group's secondary DOFs
// come after its primary in kAllocationOrder: checked on the whole shared table.
TEST(MuscleAllocation, EveryGroupsSecondaryDofsComeAfterItsPrimaryInTheOrder) {
  const auto rank = [](Joint j) {
    return std::find(kAllocationOrder.begin(), kAllocationOrder.end(), j) -
           kAllocationOrder.begin();
  };
  for (const MuscleGroup& g : muscle_groups()) {
    const config::Muscle m = joint_muscle(std::string("r_") + std::string(g.abbrev), 1, 0);
    const MuscleAllocation allocation({m}, {});  // kept alive: s refers into it
    const MuscleStrength& s = allocation.muscles()[0];
    if (!s.primary) continue;
    for (std::size_t k = 0; k < kJointCount; ++k) {
      if (s.moment_per_excitation_nm[k] == 0.0 || k == joint_index(*s.primary)) continue;
      EXPECT_LT(rank(*s.primary), rank(static_cast<Joint>(k))) << g.abbrev;
    }
  }
}

TEST(MuscleAllocation, ADesiredMomentInsideCapacityIsReproducedByExcitationsTimesStrengths) {
  const config::Profile p = seed002_subject_profile();
  JointVector desired{};
  desired[joint_index(Joint::trunk_pitch)] = 30.0;
  desired[joint_index(Joint::r_ankle_pf)] = 20.0;
  desired[joint_index(Joint::l_ankle_pf)] = -1.0;
  desired[joint_index(Joint::r_hip_fe)] = 25.0;
  desired[joint_index(Joint::l_hip_fe)] = 20.0;
  desired[joint_index(Joint::r_knee_fe)] = 20.0;
  desired[joint_index(Joint::l_knee_fe)] = 25.0;
  desired[joint_index(Joint::r_hip_ab)] = 12.0;
  desired[joint_index(Joint::l_hip_ab)] = 3.0;
  // Chosen inside what each DOF can make over its antagonists' and side effects' floor moments
  // (e.g. l_ankle -1: TA's 15 N m against GS's 9.6 N m at its 60 us floor).
  for (const bool floor_at_p_norm : {false, true}) {
    // The band's floor: 0 (seed000.toml's joint_min_us) or p_norm (the default).
    const std::vector<double> floor =
        floor_at_p_norm ? std::vector<double>{} : std::vector<double>(p.muscles.size(), 0.0);
    MuscleAllocation a(p.muscles, floor);
    const Allocation& out = a.allocate(desired, all_active());
    const JointVector made = moments_of(a, out.excitation);
    for (std::size_t k = 0; k < kJointCount; ++k) {
      EXPECT_NEAR(made[k], desired[k], 0.01 * std::abs(desired[k]))
          << "DOF " << k << (floor_at_p_norm ? " floor p_norm" : " floor 0");
      EXPECT_NEAR(out.achieved_nm[k], made[k], 1e-9);
    }
    // Each PW is the excitation's point on the recruitment curve.
    for (std::size_t i = 0; i < p.muscles.size(); ++i) {
      const double e = out.excitation[i];
      const double expected = e > 0 ? 20.0 + e * 230.0 : a.muscles()[i].floor_us;
      EXPECT_NEAR(out.pw_us[i], std::max(expected, a.muscles()[i].floor_us), 1e-9);
    }
  }
}

TEST(MuscleAllocation, AMomentBeyondCapacitySaturatesAtPmaxAndNeverLeavesTheBand) {
  const config::Profile p = seed002_subject_profile();
  MuscleAllocation a(p.muscles);  // floor = p_norm
  JointVector desired{};
  desired[joint_index(Joint::r_ankle_pf)] = 1e4;
  const Allocation& out = a.allocate(desired, only(Joint::r_ankle_pf));
  EXPECT_EQ(out.pw_us[muscle_index(p, "r_gs")], 250.0);
  EXPECT_NEAR(out.achieved_nm[joint_index(Joint::r_ankle_pf)], 55.0 + (40.0 - 20.0) / 230.0 * -15.0,
              1e-9);  // all of GS, TA at its floor

  // Any demand, sane or wild, on any DOF set: every PW stays in [floor, p_max], never NaN.
  std::mt19937 rng(14);
  std::uniform_real_distribution<double> moment(-500.0, 500.0);
  std::bernoulli_distribution on(0.6);
  for (int trial = 0; trial < 2000; ++trial) {
    JointVector d{};
    JointMask act{};
    for (std::size_t k = 0; k < kJointCount; ++k) {
      d[k] = trial % 97 == 0 ? std::nan("") : moment(rng);
      act[k] = on(rng);
    }
    const Allocation& o = a.allocate(d, act);
    for (std::size_t i = 0; i < p.muscles.size(); ++i) {
      ASSERT_TRUE(std::isfinite(o.pw_us[i]));
      ASSERT_GE(o.pw_us[i], p.muscles[i].p_norm_us) << p.muscles[i].name;
      ASSERT_LE(o.pw_us[i], p.muscles[i].p_max_us) << p.muscles[i].name;
    }
  }
}

TEST(MuscleAllocation, ANegativeMomentRecruitsOnlyTheAntagonists) {
  const config::Profile p = seed002_subject_profile();
  MuscleAllocation a(p.muscles);
  JointVector desired{};
  desired[joint_index(Joint::r_ankle_pf)] = -2.0;  // dorsiflexion
  const Allocation& out = a.allocate(desired, only(Joint::r_ankle_pf));
  for (std::size_t i = 0; i < p.muscles.size(); ++i) {
    if (p.muscles[i].name == "r_ta") {
      EXPECT_GT(out.pw_us[i], p.muscles[i].p_norm_us);
    } else {
      EXPECT_EQ(out.pw_us[i], p.muscles[i].p_norm_us) << p.muscles[i].name;
    }
  }
  // TA's 15 N m makes the 2 N m plus what GS's floor (60 us) plantarflexes.
  const double gs_floor = (60.0 - 20.0) / 230.0 * 55.0;
  EXPECT_NEAR(out.excitation[muscle_index(p, "r_ta")], (2.0 + gs_floor) / 15.0, 1e-12);
  EXPECT_NEAR(out.achieved_nm[joint_index(Joint::r_ankle_pf)], -2.0, 1e-9);

  // Negative hip F/E: no hip flexor in this set, so every hip muscle stays at its floor.
  JointVector flex{};
  flex[joint_index(Joint::l_hip_fe)] = -20.0;
  const Allocation& f = a.allocate(flex, only(Joint::l_hip_fe));
  for (std::size_t i = 0; i < p.muscles.size(); ++i) {
    EXPECT_EQ(f.pw_us[i], p.muscles[i].p_norm_us) << p.muscles[i].name;
  }
}

TEST(MuscleAllocation, RefusesAMuscleItCannotModelNamingIt) {
  const auto message = [](const std::vector<config::Muscle>& ms, const std::vector<double>& f) {
    try {
      MuscleAllocation a(ms, f);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message({joint_muscle("r_xx", 1, 0)}, {}).find("muscle 'r_xx'"), std::string::npos);
  config::Muscle flat = joint_muscle("r_ta", 1, 0);
  flat.saturation_us = flat.threshold_us;
  EXPECT_NE(message({flat}, {}).find("'r_ta': needs 0 <= threshold_us"), std::string::npos);
  EXPECT_NE(message({joint_muscle("l_gm", 1, 0)}, {300.0}).find("'l_gm': floor 300"),
            std::string::npos);
  EXPECT_NE(message({joint_muscle("l_gm", 1, 0)}, {0.0, 0.0}).find("2 floors for 1 muscles"),
            std::string::npos);
}

}  // namespace
}  // namespace stance::control
