#include "sim/mujoco/foot_wrench.hpp"

#include <mujoco/mujoco.h>

#include <stdexcept>

namespace stance::sim::mujoco {

WeldWrench::WeldWrench(const mjModel* model, int root_body)
    : root_body_(root_body),
      rows_(static_cast<std::size_t>(model->njmax)),
      joint_space_(static_cast<std::size_t>(model->nv)) {
  const int jnt = model->body_jntadr[root_body];
  if (jnt < 0 || model->jnt_type[jnt] != mjJNT_FREE || model->jnt_dofadr[jnt] != 0) {
    throw std::logic_error("WeldWrench: the root body must carry the model's first, free joint");
  }
}

Wrench WeldWrench::on_foot(const mjModel* model, mjData* data, int weld_id, Vec2 about) {
  for (int i = 0; i < data->nefc; ++i) {
    rows_[static_cast<std::size_t>(i)] =
        data->efc_type[i] == mjCNSTR_EQUALITY && data->efc_id[i] == weld_id ? data->efc_force[i]
                                                                            : 0.0;
  }
  mj_mulJacTVec(model, data, joint_space_.data(), rows_.data());
  const double* q = joint_space_.data();
  const double* r = data->xmat + 9 * root_body_;  // row-major local -> world
  const double* c = data->xpos + 3 * root_body_;
  const double f[3] = {q[0], q[1], q[2]};
  // Moment about the anchor, world axes: R * (local rotational generalized force).
  const double mc[3] = {r[0] * q[3] + r[1] * q[4] + r[2] * q[5],
                        r[3] * q[3] + r[4] * q[4] + r[5] * q[5],
                        r[6] * q[3] + r[7] * q[4] + r[8] * q[5]};
  // Moved to s: M_s = M_c + (c - s) x F.
  const double d[3] = {c[0] - about.x, c[1] - about.y, c[2]};
  Wrench w;
  w.fx = f[0];
  w.fy = f[1];
  w.fz = f[2];
  w.mx = mc[0] + d[1] * f[2] - d[2] * f[1];
  w.my = mc[1] + d[2] * f[0] - d[0] * f[2];
  w.mz = mc[2] + d[0] * f[1] - d[1] * f[0];
  return w;
}

}  // namespace stance::sim::mujoco
