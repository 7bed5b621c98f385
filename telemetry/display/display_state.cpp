#include "telemetry/display/display_state.hpp"

#include <cmath>
#include <sstream>

namespace stance::display {
namespace {

bool finite(Vec2 v) { return std::isfinite(v.x) && std::isfinite(v.y); }

std::string show(Vec2 v) {
  std::ostringstream out;
  out << '[' << v.x << ", " << v.y << ']';
  return out.str();
}

}  // namespace

std::string validate(const DisplayState& state) {
  const auto& bos = state.base_of_support_mm;
  if (bos.size() < 3) {
    return "base_of_support_mm has " + std::to_string(bos.size()) +
           " vertices: a polygon needs at least 3";
  }
  for (std::size_t i = 0; i < bos.size(); ++i) {
    if (!finite(bos[i])) {
      return "base_of_support_mm[" + std::to_string(i) + "] = " + show(bos[i]) +
             ": must be finite";
    }
  }
  for (std::size_t i = 0; i < state.postures.size(); ++i) {
    const PostureTarget& p = state.postures[i];
    const std::string where = "postures[" + std::to_string(i) + "] (" + p.name + ")";
    if (!finite(p.target_mm)) {
      return where + ".target_mm = " + show(p.target_mm) + ": must be finite";
    }
    if (!std::isfinite(p.tolerance_mm) || p.tolerance_mm <= 0.0) {
      std::ostringstream out;
      out << where << ".tolerance_mm = " << p.tolerance_mm << ": must be finite and > 0";
      return out.str();
    }
  }
  if (!finite(state.current_target_mm)) {
    return "current_target_mm = " + show(state.current_target_mm) + ": must be finite";
  }
  // An invalid CoP is not drawn, so its value may be anything (NaN is the usual marker).
  if (state.cop_valid && !finite(state.cop_mm)) {
    return "cop_mm = " + show(state.cop_mm) +
           " with cop_valid = true: must be finite (set cop_valid = false instead)";
  }
  return {};
}

}  // namespace stance::display
