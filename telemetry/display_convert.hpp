#pragma once
// rt/stance/display's IDL DisplayState into the display room's plain display::DisplayState
// (telemetry/display/display_state.hpp), which the renderer draws. Header-only, so both the
// publisher (JPEG frames) and stance-display use it without another library.
#include "telemetry/display/display_state.hpp"
#include "telemetry/idl/Telemetry.h"

namespace stance::telemetry {

inline display::DisplayState to_display_state(const msg::DisplayState& m) {
  display::DisplayState d;
  d.base_of_support_mm.reserve(m.base_of_support_mm().size());
  for (const msg::Vec2Mm& v : m.base_of_support_mm()) d.base_of_support_mm.push_back({v.x(), v.y()});
  d.postures.reserve(m.postures().size());
  for (const msg::PostureTarget& p : m.postures()) {
    d.postures.push_back(display::PostureTarget{p.name().to_string(),
                                                {p.target_mm().x(), p.target_mm().y()},
                                                p.tolerance_mm()});
  }
  d.current_target_mm = {m.current_target_mm().x(), m.current_target_mm().y()};
  d.cop_valid = m.cop_valid();
  d.cop_mm = {m.cop_mm().x(), m.cop_mm().y()};
  d.state = m.state().to_string();
  return d;
}

}  // namespace stance::telemetry
