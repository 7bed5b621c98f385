#pragma once
// The simulated subject SimOptions::model names: rung 1 (sim/world.hpp) or rung 2
// (sim/mujoco/mujoco_subject.hpp). Throws std::invalid_argument naming what is wrong when the
// profile or the options cannot build that rung.
#include <memory>

#include "config/profile.hpp"
#include "sim/subject.hpp"

namespace stance::sim {

std::unique_ptr<Subject> make_subject(const config::Profile& profile, const SimOptions& options);

}  // namespace stance::sim
