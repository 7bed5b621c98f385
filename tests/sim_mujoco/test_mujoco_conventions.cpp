// Issue 13: a test that fails if the engine's joint ordering or sign convention is misread.
// For each hinge, a known positive torque on it alone (nothing else acting: no gravity, no
// welds) gives a known acceleration of that hinge (the engine's own mass matrix: qacc =
// M^-1 tau, whose diagonal is positive), and a small positive angle moves the segment the way
// the hinge's name says, in design.md's frame.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <cstring>
#include <memory>
#include <stdexcept>
#include <tuple>
#include <string>
#include <vector>

#include "sim/mujoco/mjcf_model.hpp"
#include "sim/mujoco/segment_parameters.hpp"
#include "tests/sim/sim_test_support.hpp"

namespace stance::sim::test {
namespace {

using mujoco::Hinge;

struct Model {
  mjModel* m = nullptr;
  mjData* d = nullptr;
  explicit Model(const config::Profile& p) {
    const auto seg = mujoco::segment_parameters_from(p.subject.mass_kg, p.subject.height_m);
    const std::string xml = mujoco::mjcf_for(p, seg, 0.001);
    auto vfs = std::make_unique<mjVFS>();
    mj_defaultVFS(vfs.get());
    mj_makeEmptyFileVFS(vfs.get(), "m.xml", static_cast<int>(xml.size()));
    std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), "m.xml")], xml.data(), xml.size());
    char error[500] = "";
    m = mj_loadXML("m.xml", vfs.get(), error, sizeof error);
    mj_deleteFileVFS(vfs.get(), "m.xml");  // the VFS owns the file's buffer
    if (m == nullptr) throw std::runtime_error(error);
    d = mj_makeData(m);
  }
  ~Model() {
    mj_deleteData(d);
    mj_deleteModel(m);
  }
  int dof(Hinge h) const {
    return m->jnt_dofadr[mj_name2id(m, mjOBJ_JOINT, std::string(mujoco::hinge_info(h).name).c_str())];
  }
  int qpos(Hinge h) const {
    return m->jnt_qposadr[mj_name2id(m, mjOBJ_JOINT, std::string(mujoco::hinge_info(h).name).c_str())];
  }
  Vec3 body(const char* name) const {
    const double* x = d->xpos + 3 * mj_name2id(m, mjOBJ_BODY, name);
    return {x[0], x[1], x[2]};
  }
  Vec3 com(const char* name) const {
    const double* x = d->xipos + 3 * mj_name2id(m, mjOBJ_BODY, name);
    return {x[0], x[1], x[2]};
  }
};

// A point of the hinge's child segment and the direction it must move under a small positive
// angle, from anatomy: flexion brings the knee forward, abduction takes the limb away from the
// midline, and so on.
struct Expectation {
  Hinge hinge;
  const char* body;    // whose centre of mass moves
  Vec3 direction;      // design frame
};
const std::vector<Expectation> expectations{
    {Hinge::lumbar_flexion, "hat", {1, 0, 0}},       // trunk tips forward
    {Hinge::lumbar_bend_left, "hat", {0, 1, 0}},     // trunk bends to the left
    {Hinge::r_hip_flexion, "r_shank", {1, 0, 0}},    // knee forward
    {Hinge::l_hip_flexion, "l_shank", {1, 0, 0}},
    {Hinge::r_hip_abduction, "r_shank", {0, -1, 0}},  // right leg out to the right
    {Hinge::l_hip_abduction, "l_shank", {0, 1, 0}},   // left leg out to the left
    {Hinge::r_knee_flexion, "r_foot", {-1, 0, 0}},   // ankle backward
    {Hinge::l_knee_flexion, "l_foot", {-1, 0, 0}},
    {Hinge::r_ankle_plantarflexion, "r_foot", {0, 0, -1}},  // toes (the foot's CoM ahead) down
    {Hinge::l_ankle_plantarflexion, "l_foot", {0, 0, -1}},
};

TEST(MujocoConventions, APositiveAngleMovesEachSegmentTheWayItsNameSays) {
  Model model(subject("S1"));
  for (const Expectation& e : expectations) {
    mj_resetData(model.m, model.d);
    mj_kinematics(model.m, model.d);
    const Vec3 before = model.com(e.body);
    model.d->qpos[model.qpos(e.hinge)] = 0.05;
    mj_kinematics(model.m, model.d);
    const Vec3 after = model.com(e.body);
    const double moved = (after.x - before.x) * e.direction.x + (after.y - before.y) * e.direction.y +
                         (after.z - before.z) * e.direction.z;
    EXPECT_GT(moved, 1e-4) << mujoco::hinge_info(e.hinge).name << " moved " << e.body
                           << " the wrong way";
  }
}

TEST(MujocoConventions, InternalRotationTurnsTheFootTowardTheMidline) {
  Model model(subject("S1"));
  for (const auto& [hinge, foot, midline] :
       std::vector<std::tuple<Hinge, const char*, double>>{
           {Hinge::r_hip_internal_rotation, "r_foot", +1.0},
           {Hinge::l_hip_internal_rotation, "l_foot", -1.0}}) {
    mj_resetData(model.m, model.d);
    model.d->qpos[model.qpos(hinge)] = 0.1;
    mj_kinematics(model.m, model.d);
    // The foot's centre of mass is ahead of the ankle: turning the toes in moves it medially.
    const Vec3 ankle = model.body(foot), com = model.com(foot);
    EXPECT_GT((com.y - ankle.y) * midline, 1e-3) << mujoco::hinge_info(hinge).name;
  }
}

TEST(MujocoConventions, AKnownTorqueGivesTheKnownAccelerationOfItsHingeOnly) {
  Model model(subject("S1"));
  model.m->opt.disableflags |= mjDSBL_GRAVITY | mjDSBL_EQUALITY;
  std::vector<double> minv(static_cast<std::size_t>(model.m->nv * model.m->nv));
  for (std::size_t h = 0; h < mujoco::kHingeCount; ++h) {
    const Hinge hinge = static_cast<Hinge>(h);
    mj_resetData(model.m, model.d);
    const int dof = model.dof(hinge);
    // Through the actuator named for this hinge: its control is a joint torque, gear 1.
    model.d->ctrl[h] = 10.0;
    mj_forward(model.m, model.d);
    EXPECT_NEAR(model.d->qfrc_actuator[dof], 10.0, 1e-12) << mujoco::hinge_info(hinge).name;
    // qacc = M^-1 (10 e_dof): the engine's inverse mass matrix column, by a unit solve.
    std::vector<double> unit(static_cast<std::size_t>(model.m->nv), 0.0);
    unit[static_cast<std::size_t>(dof)] = 10.0;
    std::vector<double> expected(unit.size());
    mj_solveM(model.m, model.d, expected.data(), unit.data(), 1);
    for (int v = 0; v < model.m->nv; ++v) {
      EXPECT_NEAR(model.d->qacc[v], expected[static_cast<std::size_t>(v)], 1e-9)
          << mujoco::hinge_info(hinge).name << " dof " << v;
    }
    EXPECT_GT(model.d->qacc[dof], 0.0) << mujoco::hinge_info(hinge).name;
  }
}

}  // namespace
}  // namespace stance::sim::test
