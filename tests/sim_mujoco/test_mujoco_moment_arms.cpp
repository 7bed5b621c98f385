// Issue 13: rung 2's muscles act through moment arms per DOF from a cited source (Delp et al.
// 1990 for the lower limb, Anderson & Pandy 1999 for the erector spinae; sim/mujoco/
// moment_arms.cpp). What a user depends on: at the upright reference posture rung 2 still makes
// rung 1's table moment (the ratio is exactly 1 there); each arm has the anatomical sign and
// the source's size; away from the reference the engine's muscle moment changes by the arm's
// ratio times the table's force-length factor.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "sim/mujoco/arm_scaled_moments.hpp"
#include "sim/mujoco/moment_arms.hpp"
#include "tests/sim_mujoco/mujoco_test_support.hpp"

namespace stance::sim::test {
namespace {

using mujoco::ArmRatio;
using mujoco::Hinge;
using mujoco::moment_arm_curve;
using mujoco::MomentArmCurve;
using D = MuscleDof;
constexpr double kDeg = std::numbers::pi / 180.0;

// Every group and DOF of sim/muscle_table.cpp with an arm curve: the anatomical sign of its
// action, written from anatomy (+ = the DOF's named sense: plantarflexion, knee extension, hip
// extension, hip abduction, trunk extension), and the arm at the upright posture (m) from
// Delp et al. 1990's geometry as distributed in OpenSim gait2392 (erector spinae: Anderson &
// Pandy 1999 in the same model), computed by finite differences of the path length
// (scripts/delp_moment_arms.py on Models/Gait2392_Simbody/gait2392_thelen2003muscle.osim of
// opensim-org/opensim-models). The bound, 0.5 mm, is a transcription check at the model's
// reading; the literature's spread between subjects is wider.
struct ArmRow {
  const char* abbrev;
  MuscleDof dof;
  int sign;
  double reference_arm_m;
};
const std::vector<ArmRow>& rows() {
  static const std::vector<ArmRow> r{
      {"gs", D::ankle_pf, +1, 0.0458},   // triceps surae over the Achilles tendon
      {"gs", D::knee_ext, -1, -0.0214},  // the gastrocnemii flex the knee
      {"ta", D::ankle_pf, -1, -0.0420},  // dorsiflexor
      {"va", D::knee_ext, +1, 0.0456},   // knee extensors through the patellar mechanism
      {"vl", D::knee_ext, +1, 0.0428},
      {"am", D::hip_ext, +1, 0.0236},
      {"am", D::hip_abd, -1, -0.0577},  // adductor
      {"gx", D::hip_ext, +1, 0.0577},
      {"sm", D::hip_ext, +1, 0.0492},
      {"sm", D::hip_abd, -1, -0.0114},
      {"sm", D::knee_ext, -1, -0.0315},
      {"le", D::trunk_ext, +1, 0.0427},
      {"te", D::trunk_ext, +1, 0.0427},
      {"rf", D::hip_ext, -1, -0.0425},  // hip flexor
      {"rf", D::knee_ext, +1, 0.0497},
      {"gm", D::hip_abd, +1, 0.0428},
      {"ab", D::hip_abd, -1, -0.0648},
      {"ip", D::hip_ext, -1, -0.0389},
      {"tf", D::hip_ext, -1, -0.0346},
      {"tf", D::hip_abd, +1, 0.0492},
      {"sa", D::hip_ext, -1, -0.0451},
  };
  return r;
}

// The table's actions rung 2 keeps at a constant arm, each for the reason moment_arms.cpp
// gives (the source contradicts the table's sign, crosses zero at the reference, or has no
// such muscle).
struct ConstantArm {
  const char* abbrev;
  MuscleDof dof;
};
const std::vector<ConstantArm>& constant_arms() {
  static const std::vector<ConstantArm> c{
      {"tf", D::knee_ext}, {"sa", D::knee_ext}, {"ql", D::trunk_lateral}};
  return c;
}

constexpr const char* kAbbrevs[] = {"gs", "ta", "va", "vl", "am", "gx", "sm", "le",
                                    "te", "rf", "gm", "ab", "ip", "tf", "sa", "ql"};

TEST(MomentArms, EveryTableActionHasACurveOrIsAStatedConstant) {
  for (const char* abbrev : kAbbrevs) {
    const MuscleGroup& g = muscle_group(abbrev);
    for (std::size_t a = 0; a < g.action_count; ++a) {
      const MuscleDof dof = g.actions[a].dof;
      bool in_rows = false, constant = false;
      for (const ArmRow& r : rows()) in_rows |= (r.abbrev == g.abbrev && r.dof == dof);
      for (const ConstantArm& c : constant_arms()) constant |= (c.abbrev == g.abbrev && c.dof == dof);
      EXPECT_NE(in_rows, constant) << abbrev << " action " << a;
      EXPECT_EQ(moment_arm_curve(abbrev, dof) != nullptr, in_rows) << abbrev << " action " << a;
    }
  }
}

TEST(MomentArms, SignIsAnatomicalAndSizeIsDelps) {
  for (const ArmRow& r : rows()) {
    const MomentArmCurve* c = moment_arm_curve(r.abbrev, r.dof);
    ASSERT_NE(c, nullptr) << r.abbrev;
    const double at_reference = c->at(0.0);
    EXPECT_EQ(at_reference > 0.0 ? 1 : -1, r.sign) << r.abbrev << " dof " << int(r.dof);
    EXPECT_NEAR(at_reference, r.reference_arm_m, 0.0005) << r.abbrev << " dof " << int(r.dof);
    // The table's moment drives the same way as the arm.
    const MuscleGroup& g = muscle_group(r.abbrev);
    for (std::size_t a = 0; a < g.action_count; ++a) {
      if (g.actions[a].dof == r.dof) {
        EXPECT_EQ(g.actions[a].max_moment_nm > 0.0 ? 1 : -1, r.sign) << r.abbrev;
      }
    }
    // Every knot is filled (a short row would interpolate toward a zero arm).
    for (std::size_t i = 0; i < mujoco::kMaxArmKnots; ++i) {
      EXPECT_EQ(c->arm_m[i] != 0.0, i < c->knots) << r.abbrev << " knot " << i;
    }
  }
}

TEST(MomentArms, RatioIsExactlyOneAtTheReferenceAndInterpolatesBetweenKnots) {
  for (const ArmRow& r : rows()) {
    const MomentArmCurve& c = *moment_arm_curve(r.abbrev, r.dof);
    const ArmRatio ratio(c);
    EXPECT_EQ(ratio.at(0.0), 1.0) << r.abbrev;
    const double ref = c.at(0.0);
    // Midway between the first two knots, and held beyond the last.
    const double mid = (c.first_deg + 0.5 * c.step_deg) * kDeg;
    EXPECT_NEAR(ratio.at(mid), 0.5 * (c.arm_m[0] + c.arm_m[1]) / ref, 1e-12) << r.abbrev;
    const double beyond = (c.first_deg + c.step_deg * static_cast<double>(c.knots + 3)) * kDeg;
    EXPECT_NEAR(ratio.at(beyond), c.arm_m[c.knots - 1] / ref, 1e-12) << r.abbrev;
  }
  // The vasti at 60 deg of knee flexion (knee extension -60): Delp's 0.0360 m over 0.0456 m.
  EXPECT_NEAR(ArmRatio(*moment_arm_curve("va", D::knee_ext)).at(-60.0 * kDeg), 0.0360 / 0.0456,
              1e-12);
}

TEST(MomentArms, ACurveWithoutAReferenceKnotIsRefused) {
  const MomentArmCurve off_grid{"va", D::knee_ext, -25, 10, 3, {0.03, 0.04, 0.05}};
  EXPECT_THROW(ArmRatio{off_grid}, std::logic_error);
  const MomentArmCurve zero_at_reference{"sa", D::knee_ext, -10, 10, 3, {0.01, 0.0, 0.01}};
  EXPECT_THROW(ArmRatio{zero_at_reference}, std::logic_error);
}

// Every S2 muscle at full activation, the joints moving: at the reference posture rung 2's
// moments are rung 1's (add_muscle_moments) bit for bit, the moment-velocity factor included;
// flexed, each DOF's moment is rung 1's terms with the arm ratio on the moment and on the
// joint rate the moment-velocity factor sees.
TEST(ArmScaledMoments, AreRung1sAtTheReferenceAndScaleMomentAndRateAway) {
  const config::Profile p = subject("S2");
  MuscleBank bank(p.muscles, MuscleParams{});
  for (const config::Muscle& m : p.muscles) {
    bank.command(m.channel, static_cast<int>(m.saturation_us + 1), m.amplitude_ma, 0);
  }
  for (int i = 1; i <= 2000; ++i) bank.step(from_ms(i), 0.001);
  const mujoco::ArmScaledMoments arms(bank);

  JointKinematics k;
  for (std::size_t s = 0; s < 2; ++s) {
    for (std::size_t d = 0; d < kMuscleDofCount; ++d) {
      k.rate[s][d] = 0.3 * (1.0 + static_cast<double>(d)) * (s == 0 ? 1.0 : -1.0);
    }
  }
  JointMoments rung1, rung2;
  add_muscle_moments(bank, k, rung1);
  arms.add(bank, k, rung2);
  for (std::size_t s = 0; s < 2; ++s) {
    for (std::size_t d = 0; d < kMuscleDofCount; ++d) {
      EXPECT_EQ(rung2.moment[s][d], rung1.moment[s][d]) << "side " << s << " dof " << d;
    }
  }

  // Right knee flexed 60 deg, extending at 1 rad/s: the vasti's arm ratio 0.0360 / 0.0456.
  JointKinematics flexed;
  flexed.angle[0][static_cast<std::size_t>(D::knee_ext)] = -60.0 * kDeg;
  flexed.rate[0][static_cast<std::size_t>(D::knee_ext)] = 1.0;
  JointMoments got;
  arms.add(bank, flexed, got);
  double expected = 0.0;
  for (std::size_t i = 0; i < bank.size(); ++i) {
    const MuscleUnit& u = bank[i];
    if (u.side != Side::right) continue;
    for (std::size_t a = 0; a < u.group->action_count; ++a) {
      const MuscleAction& act = u.group->actions[a];
      if (act.dof != D::knee_ext) continue;
      const double sign = act.max_moment_nm > 0.0 ? 1.0 : -1.0;
      const double ratio = arms.ratio(i, a, -60.0 * kDeg);
      expected += u.drive() * act.max_moment_nm * u.share *
                  u.angle_curves[a].factor(sign * 60.0 * kDeg) *
                  moment_velocity_factor(sign * ratio * 1.0) * ratio;
      if (u.group->abbrev == "va") {
        EXPECT_NEAR(ratio, 0.0360 / 0.0456, 1e-12);
      }
    }
  }
  EXPECT_NEAR(got.at(Side::right, D::knee_ext), expected, 1e-9 * std::abs(expected));
}

// The engine's muscle moment with one muscle at full activation, at a hinge angle set by hand,
// over the same at the reference posture: Delp's arm ratio times the table's force-length
// factor (sim/muscle_table.cpp angle_curve, written out here), the joint at rest.
struct FlexedCase {
  std::string subject, muscle;
  Hinge hinge;
  double hinge_deg;           // in the hinge's named sense (flexion, plantarflexion, ...)
  double arm_m, reference_arm_m;  // Delp (moment_arms.cpp's knots)
  double force_length, reference_force_length;
};
std::vector<FlexedCase> flexed_cases() {
  return {
      // Vasti: knee extension -30 deg; force-length 0.6 + 0.8 x 0.524 rad, clamped to 1.
      {"S2", "r_va", Hinge::r_knee_flexion, 30.0, 0.0448, 0.0456, 1.0, 0.6},
      {"S2", "r_va", Hinge::r_knee_flexion, 60.0, 0.0360, 0.0456, 1.0, 0.6},
      // Triceps surae at 20 deg of dorsiflexion: 0.75 + 0.9 x 0.349, clamped to 1.
      {"S2", "r_gs", Hinge::r_ankle_plantarflexion, -20.0, 0.0387, 0.0458, 1.0, 0.75},
      // Gluteus maximus at 30 deg of hip flexion: 0.4 + 1.15 x 0.524, clamped to 1.
      {"S2", "r_gx", Hinge::r_hip_flexion, 30.0, 0.0498, 0.0577, 1.0, 0.4},
      // Erector spinae at 20 deg of lumbar flexion: 0.8 + 0.3 x 0.349.
      {"S1", "r_le", Hinge::lumbar_flexion, 20.0, 0.0327, 0.0427, 0.8 + 0.3 * 20.0 * kDeg, 0.8},
  };
}

class MuscleAtAFlexedPosture : public ::testing::TestWithParam<FlexedCase> {};

double moment_after_setting(const MujocoSubject& standing, Hinge h, double angle_rad) {
  std::unique_ptr<MujocoSubject> s = standing.snapshot();
  const mjModel* m = s->engine_model_ptr();
  mjData* d = s->engine_data_for_fault_injection();
  const int jnt = mj_name2id(m, mjOBJ_JOINT, std::string(mujoco::hinge_info(h).name).c_str());
  d->qpos[m->jnt_qposadr[jnt]] = angle_rad;
  d->qvel[m->jnt_dofadr[jnt]] = 0.0;
  // One physics step: its forces are computed from the state just written.
  s->advance_to(s->now() + s->physics_step());
  return s->muscle_moment(h);
}

TEST_P(MuscleAtAFlexedPosture, ChangesByTheArmRatioTimesTheForceLengthFactor) {
  const FlexedCase& c = GetParam();
  const config::Profile p = subject(c.subject);
  SimOptions o = quiet_options();
  o.walker = false;
  const auto stim = commands(p, [&](const config::Muscle& m) {
    return m.name == c.muscle ? static_cast<int>(m.saturation_us + 1) : 0;
  });
  const std::unique_ptr<MujocoSubject> s = standing_3d(p, stim, 3.0, o);
  ASSERT_EQ(s->truth().phase, SubjectPhase::standing) << s->truth().fall_reason;

  const double reference = moment_after_setting(*s, c.hinge, 0.0);
  const double flexed = moment_after_setting(*s, c.hinge, c.hinge_deg * kDeg);
  ASSERT_NE(reference, 0.0);
  const double expected =
      (c.arm_m / c.reference_arm_m) * (c.force_length / c.reference_force_length);
  EXPECT_NEAR(flexed / reference, expected, 1e-6 * expected)
      << c.muscle << " at " << c.hinge_deg << " deg: " << flexed << " vs " << reference << " N*m";
  // Without the arm the ratio would be the force-length factor's alone: the arm is visible.
  EXPECT_GT(std::abs(flexed / reference - c.force_length / c.reference_force_length), 0.01);
}

INSTANTIATE_TEST_SUITE_P(Delp1990, MuscleAtAFlexedPosture, ::testing::ValuesIn(flexed_cases()),
                         [](const ::testing::TestParamInfo<FlexedCase>& param_info) {
                           const FlexedCase& c = param_info.param;
                           return c.muscle + "_" +
                                  std::to_string(static_cast<int>(std::abs(c.hinge_deg))) + "deg";
                         });

}  // namespace
}  // namespace stance::sim::test
