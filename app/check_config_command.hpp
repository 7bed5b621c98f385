#pragma once
#include <optional>
#include <string>

#include "sim/subject.hpp"

namespace stance::app {

// `stance check-config FILE [--model two-plane|3d]`: loads and validates; prints the profile or
// every problem. With a model, it also builds that simulated subject from the profile, so a
// profile the rung cannot run is refused now rather than when a session starts: rung 2 refuses
// a height outside 1.4-2.1 m or a body mass index outside 15-40 (its segment scaling's range,
// sim/mujoco/segment_parameters.hpp), naming subject.height_m or subject.mass_kg. Without a
// model only the loader's checks run, as before. Returns 0 when the profile is valid (for that
// model), 2 when it is rejected.
int check_config(const std::string& profile, const std::string& limits_file,
                 std::optional<sim::SubjectModel> model = std::nullopt);

}  // namespace stance::app
