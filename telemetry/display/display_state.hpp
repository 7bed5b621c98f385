#pragma once
// What the subject's CoP target display shows (seed 001 Fig. 2c), as plain data with no DDS
// or OpenCV types: the telemetry room converts its IDL DisplayState into this, and the
// renderer (render.hpp) draws it. All positions are in the design frame (design.md "Frames":
// x anterior, y left, origin midway between the ankles), in millimetres.
#include <string>
#include <vector>

#include "core/geometry.hpp"

namespace stance::display {

// One yellow circle of Fig. 2c: a posture's CoP target and how close counts as "on it".
struct PostureTarget {
  std::string name;  // "erect", "forward", ... (config/profile.hpp Posture::name)
  Vec2 target_mm;
  double tolerance_mm = 10.0;  // drawn as the yellow circle's radius
};

struct DisplayState {
  std::vector<Vec2> base_of_support_mm;  // polygon, vertices in order (either winding), >= 3
  std::vector<PostureTarget> postures;   // yellow circles
  Vec2 current_target_mm;                // the blue circle: where the subject should lean now
  bool cop_valid = false;                // false: no green circle (e.g. seated, plates stale)
  Vec2 cop_mm;                           // the green circle, read only when cop_valid
  std::string state;                     // supervisor state as spelled in design.md, or ""
};

// Empty when `state` can be drawn; otherwise what is wrong, naming the field and value
// (e.g. "postures[2].tolerance_mm = -1: must be finite and > 0").
std::string validate(const DisplayState& state);

}  // namespace stance::display
