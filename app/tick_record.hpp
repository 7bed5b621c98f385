#pragma once
// Everything one control tick produced, as recorded and summarised. One row of --record.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/geometry.hpp"
#include "config/profile.hpp"
#include "core/pull.hpp"
#include "core/sensors.hpp"
#include "core/time.hpp"
#include "states/types.hpp"

namespace stance::app {

struct TickRecord {
  Nanos t = 0;
  std::uint64_t tick = 0;
  states::State state = states::State::sit;
  bool ramp = false;
  safety::FaultAction action = safety::FaultAction::none;
  bool feedback_on = false;
  bool closed_loop = false;
  // The controller whose output the request follows (issue 14), and while a switch blends,
  // the one it blends from: recorded as "cop", "joint", or "cop>joint" / "joint>cop".
  config::ControllerMode controller = config::ControllerMode::cop;
  bool blending = false;
  config::ControllerMode blend_from = config::ControllerMode::cop;
  // The joint controller's error, reference - measured angle (rad), per core/sensors.hpp
  // Joint; has_joint_error false (recorded as empty fields) when no joint reference is held.
  bool has_joint_error = false;
  std::array<double, kJointCount> joint_error_rad{};

  bool cop_valid = false;
  Vec2 cop_mm{};     // exactly what the controller used
  Vec2 target_mm{};  // CoP reference r
  double c_ap = 0.0;  // PID outputs (seed 001 eq 3)
  double c_ml = 0.0;
  bool clamped = false;  // the interlock changed a request this tick
  std::string active_flags;  // raised safety flags, ';'-separated (SafetyFlags::active_list)

  double fz_left_n = 0.0;
  double fz_right_n = 0.0;
  Vec3 walker_n{};  // total force the walker exerts on the subject (both handles)
  double pull_n = 0.0;
  std::optional<PullDirection> pull_dir;

  std::vector<int> applied_pw_us;  // per muscle, as the stimulator reports applied
};

}  // namespace stance::app
