#pragma once
// Shared set-ups for the 3-D subject's tests: S1 (or another profile) standing on rung 2.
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

}  // namespace stance::sim::test
