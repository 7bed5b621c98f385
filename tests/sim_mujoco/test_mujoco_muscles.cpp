// Issue 13 "It must show": every muscle group, stimulated alone at full activation from the
// standing posture, makes a joint moment of the anatomical sign on each DOF it crosses, read
// from the engine (MuJoCo's actuator force in joint space, qfrc_actuator), and its isometric
// size is rung 1's table (sim/muscle_table.cpp, on seed 000 Table I) within 5 %.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <map>
#include <string>
#include <vector>

#include "tests/sim_mujoco/mujoco_test_support.hpp"

namespace stance::sim::test {
namespace {

using mujoco::Hinge;

// The anatomical actions, written from anatomy (not from the code's table): the hinge (right
// side; the left is its mirror) and the sign of the moment on it, + in the hinge's named
// sense (mjcf_model.hpp: flexion, abduction, plantarflexion, bend toward the left ...).
struct Anatomy {
  std::string abbrev;
  std::vector<std::pair<Hinge, int>> right;  // hinge, sign
};
const std::vector<Anatomy>& anatomy() {
  static const std::vector<Anatomy> a{
      {"gs", {{Hinge::r_ankle_plantarflexion, +1}, {Hinge::r_knee_flexion, +1}}},
      {"ta", {{Hinge::r_ankle_plantarflexion, -1}}},
      {"va", {{Hinge::r_knee_flexion, -1}}},
      {"vl", {{Hinge::r_knee_flexion, -1}}},
      {"am", {{Hinge::r_hip_flexion, -1}, {Hinge::r_hip_abduction, -1}}},
      {"gx", {{Hinge::r_hip_flexion, -1}}},
      {"sm", {{Hinge::r_hip_flexion, -1}, {Hinge::r_hip_abduction, -1}, {Hinge::r_knee_flexion, +1}}},
      {"le", {{Hinge::lumbar_flexion, -1}}},
      {"te", {{Hinge::lumbar_flexion, -1}}},
      {"rf", {{Hinge::r_hip_flexion, +1}, {Hinge::r_knee_flexion, -1}}},
      {"gm", {{Hinge::r_hip_abduction, +1}}},
      {"ab", {{Hinge::r_hip_abduction, -1}}},
      {"ip", {{Hinge::r_hip_flexion, +1}}},
      {"tf", {{Hinge::r_hip_flexion, +1}, {Hinge::r_hip_abduction, +1}, {Hinge::r_knee_flexion, +1}}},
      {"sa", {{Hinge::r_hip_flexion, +1}, {Hinge::r_knee_flexion, +1}}},
      // The right quadratus lumborum bends the trunk to the right: negative on bend_left.
      {"ql", {{Hinge::lumbar_bend_left, -1}}},
  };
  return a;
}

Hinge mirrored(Hinge h) {
  switch (h) {
    case Hinge::r_hip_flexion: return Hinge::l_hip_flexion;
    case Hinge::r_hip_abduction: return Hinge::l_hip_abduction;
    case Hinge::r_hip_internal_rotation: return Hinge::l_hip_internal_rotation;
    case Hinge::r_knee_flexion: return Hinge::l_knee_flexion;
    case Hinge::r_ankle_plantarflexion: return Hinge::l_ankle_plantarflexion;
    case Hinge::r_ankle_inversion: return Hinge::l_ankle_inversion;
    default: return h;  // the lumbar hinges are shared
  }
}

std::string abbrev_of(const std::string& muscle) {
  const std::size_t a = muscle.find('_') + 1;
  const std::size_t b = muscle.find('_', a);
  return muscle.substr(a, b == std::string::npos ? std::string::npos : b - a);
}

// One case per profile muscle of S1 and S2.
struct Case {
  std::string subject, muscle;
};
std::vector<Case> cases() {
  std::vector<Case> out;
  for (const char* name : {"S1", "S2"}) {
    for (const config::Muscle& m : subject(name).muscles) {
      // S2's left GM "was not functional" (seed 001 §2.2): its profile gives it no current.
      if (m.amplitude_ma > 0.0 && m.p_max_us > 0) out.push_back({name, m.name});
    }
  }
  return out;
}

class MuscleAlone : public ::testing::TestWithParam<Case> {};

TEST_P(MuscleAlone, MakesItsAnatomicalMomentsAtRung1sIsometricSize) {
  const config::Profile p = subject(GetParam().subject);
  const config::Muscle* muscle = nullptr;
  for (const config::Muscle& m : p.muscles) {
    if (m.name == GetParam().muscle) muscle = &m;
  }
  ASSERT_NE(muscle, nullptr);
  SimOptions o = quiet_options();
  o.walker = false;
  MujocoSubject s(p, o);
  // Full activation: this muscle alone at its saturating PW through the 3 s rise (activation
  // settles in a few hundred ms), then the first step from the standing posture at rest.
  const std::vector<safety::ChannelCommand> stim =
      commands(p, [&](const config::Muscle& m) {
        return m.name == muscle->name ? static_cast<int>(m.saturation_us + 1) : 0;
      });
  s.apply_stimulation(stim);
  s.begin_rise(0, from_seconds(3.0));
  s.advance_to(from_seconds(3.0) + from_ms(1));
  ASSERT_EQ(s.truth().phase, SubjectPhase::standing) << s.truth().fall_reason;

  const MuscleUnit& unit = s.muscles()[s.muscles().index_of_channel(muscle->channel)];
  ASSERT_NEAR(unit.drive(), 1.0, 1e-6);
  const std::string abbrev = abbrev_of(muscle->name);
  const bool left = muscle->name.rfind("l_", 0) == 0;
  const Anatomy* a = nullptr;
  for (const Anatomy& x : anatomy()) {
    if (x.abbrev == abbrev) a = &x;
  }
  ASSERT_NE(a, nullptr) << abbrev;

  // Expected size: rung 1's table at the reference posture (angle factor at reference,
  // isometric), this electrode's share.
  const MuscleGroup& g = muscle_group(abbrev);
  const mjModel* m = s.engine_model_ptr();
  const mjData* d = s.engine_data();
  std::map<Hinge, double> expected;
  for (const auto& [hinge_right, sign] : a->right) {
    const Hinge h = left ? mirrored(hinge_right) : hinge_right;
    // The left quadratus lumborum bends to the left: the lumbar hinge is not mirrored by name.
    const int anatomical = (left && h == Hinge::lumbar_bend_left) ? -sign : sign;
    // The table's action on this hinge's DOF.
    double size = 0.0;
    for (std::size_t i = 0; i < g.action_count; ++i) {
      const MuscleDof dof = g.actions[i].dof;
      const bool matches =
          (dof == MuscleDof::ankle_pf && (h == Hinge::r_ankle_plantarflexion || h == Hinge::l_ankle_plantarflexion)) ||
          (dof == MuscleDof::knee_ext && (h == Hinge::r_knee_flexion || h == Hinge::l_knee_flexion)) ||
          (dof == MuscleDof::hip_ext && (h == Hinge::r_hip_flexion || h == Hinge::l_hip_flexion)) ||
          (dof == MuscleDof::hip_abd && (h == Hinge::r_hip_abduction || h == Hinge::l_hip_abduction)) ||
          (dof == MuscleDof::trunk_ext && h == Hinge::lumbar_flexion) ||
          (dof == MuscleDof::trunk_lateral && h == Hinge::lumbar_bend_left);
      if (matches) {
        size = std::abs(g.actions[i].max_moment_nm) * unit.share * unit.angle_curves[i].at_reference;
      }
    }
    ASSERT_GT(size, 0.0) << abbrev << ": the table has no action on " << mujoco::hinge_info(h).name;
    expected[h] = anatomical * size;
  }
  for (std::size_t hi = 0; hi < mujoco::kHingeCount; ++hi) {
    const Hinge h = static_cast<Hinge>(hi);
    const int jnt = mj_name2id(m, mjOBJ_JOINT, std::string(mujoco::hinge_info(h).name).c_str());
    const double engine = d->qfrc_actuator[m->jnt_dofadr[jnt]];
    const auto it = expected.find(h);
    if (it == expected.end()) {
      EXPECT_EQ(engine, 0.0) << muscle->name << " acts on " << mujoco::hinge_info(h).name
                             << ", which it does not cross";
      continue;
    }
    EXPECT_EQ(engine > 0.0, it->second > 0.0)
        << muscle->name << " on " << mujoco::hinge_info(h).name << ": engine " << engine
        << " N*m, anatomy says " << (it->second > 0 ? "+" : "-");
    EXPECT_NEAR(engine, it->second, 0.05 * std::abs(it->second))
        << muscle->name << " on " << mujoco::hinge_info(h).name;
  }
}

INSTANTIATE_TEST_SUITE_P(S1AndS2, MuscleAlone, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<Case>& param_info) {
                           return param_info.param.subject + "_" + param_info.param.muscle;
                         });

}  // namespace
}  // namespace stance::sim::test
