#pragma once
// The wrench a weld exerts on its foot, as a force plate under that foot measures it (force on
// the foot, moment about the plate's surface centre, design frame; core/sensors.hpp's Wrench).
//
// Why not MuJoCo's own readings: in 2.2.2 a weld's moment read through force/torque sensors or
// cfrc_ext is twice the true value (measured; issue 13). The weld's constraint forces are
// right, whatever the scaling of their rows, once mapped to joint space: qfrc = J^T f over the
// weld's rows (mj_mulJacTVec). The model's root is the pelvis' free joint, through which
// every body moves: its three translational DOF receive the force F on the foot and its three
// rotational DOF (local axes) receive R^T M_c, the moment about the joint's anchor (the pelvis
// origin), because a wrench (F at p, M) does work F.(w x (p - c)) + M.w under a rotation w.
// Both are inverted exactly here and the moment moved to the plate centre.
#include <vector>

#include "core/geometry.hpp"
#include "core/sensors.hpp"

struct mjModel_;
struct mjData_;

namespace stance::sim::mujoco {

class WeldWrench {
 public:
  // `root_body`: the body carrying the model's free joint (its DOF must be the first six).
  WeldWrench(const mjModel_* model, int root_body);
  // After mj_step2 (or mj_forward) on `data`: the wrench of equality constraint `weld_id`
  // about the point (about.x, about.y, 0).
  Wrench on_foot(const mjModel_* model, mjData_* data, int weld_id, Vec2 about);

 private:
  int root_body_;
  std::vector<double> rows_, joint_space_;
};

}  // namespace stance::sim::mujoco
