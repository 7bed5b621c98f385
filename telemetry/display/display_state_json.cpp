#include "telemetry/display/display_state_json.hpp"

#include <cmath>
#include <stdexcept>

namespace stance::display {
namespace {

nlohmann::json point(Vec2 v) { return nlohmann::json::array({v.x, v.y}); }

Vec2 read_point(const nlohmann::json& j, const std::string& key) {
  if (!j.is_array() || j.size() != 2 || !j[0].is_number() || !j[1].is_number()) {
    throw std::invalid_argument(key + " must be an [x, y] array of two numbers, got " + j.dump());
  }
  return {j[0].get<double>(), j[1].get<double>()};
}

const nlohmann::json& required(const nlohmann::json& object, const std::string& key,
                               const std::string& where) {
  const auto it = object.find(key);
  if (it == object.end()) throw std::invalid_argument(where + key + " is missing");
  return *it;
}

}  // namespace

nlohmann::json to_json(const DisplayState& state) {
  nlohmann::json j;
  j["base_of_support_mm"] = nlohmann::json::array();
  for (const Vec2& v : state.base_of_support_mm) j["base_of_support_mm"].push_back(point(v));
  j["postures"] = nlohmann::json::array();
  for (const PostureTarget& p : state.postures) {
    j["postures"].push_back(
        {{"name", p.name}, {"target_mm", point(p.target_mm)}, {"tolerance_mm", p.tolerance_mm}});
  }
  j["current_target_mm"] = point(state.current_target_mm);
  j["cop_valid"] = state.cop_valid;
  // JSON has no NaN: an invalid CoP (often NaN) is written as null.
  const bool cop_finite = std::isfinite(state.cop_mm.x) && std::isfinite(state.cop_mm.y);
  j["cop_mm"] = cop_finite ? point(state.cop_mm) : nlohmann::json(nullptr);
  j["state"] = state.state;
  return j;
}

DisplayState display_state_from_json(const nlohmann::json& j) {
  if (!j.is_object()) throw std::invalid_argument("a display state must be a JSON object");
  DisplayState state;
  const nlohmann::json& bos = required(j, "base_of_support_mm", "");
  if (!bos.is_array()) throw std::invalid_argument("base_of_support_mm must be an array");
  for (std::size_t i = 0; i < bos.size(); ++i) {
    state.base_of_support_mm.push_back(
        read_point(bos[i], "base_of_support_mm[" + std::to_string(i) + "]"));
  }
  if (const auto postures = j.find("postures"); postures != j.end()) {
    if (!postures->is_array()) throw std::invalid_argument("postures must be an array");
    for (std::size_t i = 0; i < postures->size(); ++i) {
      const nlohmann::json& p = (*postures)[i];
      const std::string where = "postures[" + std::to_string(i) + "].";
      if (!p.is_object()) throw std::invalid_argument(where + " must be an object");
      PostureTarget target;
      const nlohmann::json& name = required(p, "name", where);
      if (!name.is_string()) throw std::invalid_argument(where + "name must be a string");
      target.name = name.get<std::string>();
      target.target_mm = read_point(required(p, "target_mm", where), where + "target_mm");
      const nlohmann::json& tolerance = required(p, "tolerance_mm", where);
      if (!tolerance.is_number()) {
        throw std::invalid_argument(where + "tolerance_mm must be a number");
      }
      target.tolerance_mm = tolerance.get<double>();
      state.postures.push_back(std::move(target));
    }
  }
  state.current_target_mm =
      read_point(required(j, "current_target_mm", ""), "current_target_mm");
  const nlohmann::json& valid = required(j, "cop_valid", "");
  if (!valid.is_boolean()) throw std::invalid_argument("cop_valid must be true or false");
  state.cop_valid = valid.get<bool>();
  const auto cop = j.find("cop_mm");
  if (cop != j.end() && !cop->is_null()) {
    state.cop_mm = read_point(*cop, "cop_mm");
  } else if (state.cop_valid) {
    throw std::invalid_argument("cop_mm is missing or null while cop_valid is true");
  } else {
    state.cop_mm = {std::nan(""), std::nan("")};
  }
  if (const auto name = j.find("state"); name != j.end()) {
    if (!name->is_string()) throw std::invalid_argument("state must be a string");
    state.state = name->get<std::string>();
  }
  if (const std::string error = validate(state); !error.empty()) {
    throw std::invalid_argument(error);
  }
  return state;
}

}  // namespace stance::display
