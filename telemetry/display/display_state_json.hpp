#pragma once
// DisplayState as JSON, one object per line in a replay file (stance-display --replay): lets
// the display run and be tested without a DDS publisher, and lets a session's display be
// recorded and shown again. Points are [x, y] arrays in design-frame mm:
//   {"base_of_support_mm": [[-64, 156], [191, 156], [191, -156], [-64, -156]],
//    "postures": [{"name": "erect", "target_mm": [20, 0], "tolerance_mm": 10}],
//    "current_target_mm": [20, 0], "cop_valid": true, "cop_mm": [18.5, -2.0],
//    "state": "stand"}
// "cop_mm" may be omitted or null when cop_valid is false; "postures" and "state" may be
// omitted (none, "").
#include <nlohmann/json.hpp>

#include "telemetry/display/display_state.hpp"

namespace stance::display {

nlohmann::json to_json(const DisplayState& state);

// Throws std::invalid_argument naming the missing or mistyped key, or validate()'s message.
DisplayState display_state_from_json(const nlohmann::json& json);

}  // namespace stance::display
