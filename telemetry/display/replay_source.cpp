#include "telemetry/display/replay_source.hpp"

#include <fstream>
#include <stdexcept>
#include <string>

#include "telemetry/display/display_state_json.hpp"

namespace stance::display {

ReplaySource::ReplaySource(const std::filesystem::path& file)
    : description_("replay " + file.string()) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error("cannot open the replay file " + file.string());
  std::string line;
  std::size_t number = 0;
  while (std::getline(in, line)) {
    ++number;
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    const std::string where = file.string() + ":" + std::to_string(number) + ": ";
    nlohmann::json json;
    try {
      json = nlohmann::json::parse(line);
    } catch (const nlohmann::json::parse_error& e) {
      throw std::runtime_error(where + "not JSON: " + e.what());
    }
    try {
      states_.push_back(display_state_from_json(json));
    } catch (const std::invalid_argument& e) {
      throw std::runtime_error(where + e.what());
    }
  }
  if (in.bad()) throw std::runtime_error("cannot read the replay file " + file.string());
  if (states_.empty()) {
    throw std::runtime_error("the replay file " + file.string() + " holds no display state");
  }
}

ReplaySource::ReplaySource(std::vector<DisplayState> states, std::string description)
    : states_(std::move(states)), description_(std::move(description)) {
  for (std::size_t i = 0; i < states_.size(); ++i) {
    if (const std::string error = validate(states_[i]); !error.empty()) {
      throw std::runtime_error(description_ + ": state " + std::to_string(i) + ": " + error);
    }
  }
}

std::optional<DisplayState> ReplaySource::next() {
  if (finished()) return std::nullopt;
  return states_[position_++];
}

void write_replay(const std::filesystem::path& file, const std::vector<DisplayState>& states) {
  std::ofstream out(file);
  if (!out) throw std::runtime_error("cannot create the replay file " + file.string());
  for (const DisplayState& s : states) out << to_json(s).dump() << '\n';
  out.flush();
  if (!out) throw std::runtime_error("cannot write the replay file " + file.string());
}

}  // namespace stance::display
