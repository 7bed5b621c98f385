// Reading a loaded --record file's columns for identify (declared in recorded_session.hpp);
// apart so that the replay and the fit do not need the CSV reader.
#include "app/recording_file.hpp"
#include "design/identify/recorded_session.hpp"

namespace stance::design::identify {

RecordedColumns read_columns(const app::Recording& recording, const config::Profile& subject) {
  RecordedColumns c;
  c.file = recording.file().string();
  // Recording::numbers/text throw "<file>: no <column> column"; the refusal keeps that text.
  const auto numbers = [&](std::string_view col) -> const std::vector<double>& {
    try {
      return recording.numbers(col);
    } catch (const app::RecordingError& e) {
      throw IdentifyError(e.what());
    }
  };
  const auto text = [&](std::string_view col) -> const std::vector<std::string>& {
    try {
      return recording.text(col);
    } catch (const app::RecordingError& e) {
      throw IdentifyError(e.what());
    }
  };
  // Check the fitted outputs first: their absence is what a user most needs to hear about.
  c.walker_x_n = numbers("walker_x_n");
  c.walker_y_n = numbers("walker_y_n");
  c.cop_x_mm = numbers("cop_x_mm");
  c.cop_y_mm = numbers("cop_y_mm");
  c.t_s = numbers("t_s");
  c.state = text("state");
  c.ramp = numbers("ramp");
  c.target_x_mm = numbers("target_x_mm");
  c.target_y_mm = numbers("target_y_mm");
  c.pull_n = numbers("pull_n");
  c.pull_dir = text("pull_dir");
  for (const config::Muscle& m : subject.muscles) c.pw_us.push_back(numbers("pw_" + m.name));
  return c;
}

}  // namespace stance::design::identify
