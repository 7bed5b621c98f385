#pragma once
// Shared set-ups for the 3-D subject's tests: S1 (or another profile) standing on rung 2.
#include <mujoco/mujoco.h>

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "sim/mujoco/mujoco_subject.hpp"
#include "tests/sim/sim_test_support.hpp"

namespace stance::sim::test {

inline std::unique_ptr<MujocoSubject> standing_3d(
    const config::Profile& p, const std::vector<safety::ChannelCommand>& stim, double until_s,
    SimOptions options = quiet_options()) {
  auto s = std::make_unique<MujocoSubject>(p, options);
  stand(*s, stim, from_seconds(until_s));
  return s;
}

// The whole body's angular momentum about its centre of mass for the engine's present state.
inline std::array<double, 3> angular_momentum(const MujocoSubject& s) {
  const mjModel* m = s.engine_model_ptr();
  mjData* d = mj_copyData(nullptr, m, s.engine_data());
  mj_forward(m, d);
  mj_subtreeVel(m, d);
  const std::array<double, 3> h{d->subtree_angmom[0], d->subtree_angmom[1], d->subtree_angmom[2]};
  mj_deleteData(d);
  return h;
}

}  // namespace stance::sim::test
