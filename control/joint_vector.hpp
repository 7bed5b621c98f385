#pragma once
// One value per feedback DOF (core/sensors.hpp Joint, seed 000 §II.B's order), the vector
// every joint-feedback piece of control/ passes around: angles, errors, moments, masks.
#include <array>
#include <cstddef>

#include "core/sensors.hpp"

namespace stance::control {

using JointVector = std::array<double, kJointCount>;  // indexed by Joint
using JointMask = std::array<bool, kJointCount>;

constexpr std::size_t joint_index(Joint j) { return static_cast<std::size_t>(j); }

}  // namespace stance::control
