#pragma once
// A recorded display session: a JSON Lines file, one DisplayState per line in the format of
// display_state_json.hpp (blank lines and lines starting with '#' are skipped). Each frame
// takes the next line; the source is finished after the last.
#include <cstddef>
#include <filesystem>
#include <vector>

#include "telemetry/display/state_source.hpp"

namespace stance::display {

class ReplaySource final : public DisplayStateSource {
 public:
  // Reads and validates the whole file. Throws std::runtime_error naming the file (and the
  // line and key) when it cannot be read, holds an invalid state, or holds no state at all.
  explicit ReplaySource(const std::filesystem::path& file);
  explicit ReplaySource(std::vector<DisplayState> states, std::string description = "replay");

  std::optional<DisplayState> next() override;
  bool finished() const override { return position_ >= states_.size(); }
  std::string describe() const override { return description_; }
  std::size_t size() const { return states_.size(); }

 private:
  std::vector<DisplayState> states_;
  std::size_t position_ = 0;
  std::string description_;
};

// Writes `states` as a replay file (one JSON object per line). Throws std::runtime_error
// naming the file if it cannot be written.
void write_replay(const std::filesystem::path& file, const std::vector<DisplayState>& states);

}  // namespace stance::display
