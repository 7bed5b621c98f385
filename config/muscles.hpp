#pragma once
// Internal to config/: reading and validating the [[muscle]] array of a profile.
#include <vector>

#include "config/model_bounds.hpp"
#include "config/profile.hpp"
#include "config/toml_reader.hpp"

namespace stance::config::detail {

// Recruitment curve used when a [[muscle]] gives no threshold_us / saturation_us (see the
// citations in muscles.cpp). Per electrode type, indexed by Electrode.
struct RecruitmentDefault {
  int threshold_us;
  int saturation_us;
};
RecruitmentDefault default_recruitment(Electrode e);

// Reads every [[muscle]] table, checks each against `limits` (the site limits already
// narrowed by the profile), its strength_scale against `bounds`, and the set against itself
// (names, channels). Problems go to `problems`; muscles that read cleanly enough to be checked
// are appended to `out`.
void read_muscles(const toml::array& muscles, const SiteLimits& limits, const ModelBounds& bounds,
                  Problems& problems, std::vector<Muscle>& out);

// One of seed 001 Table 2's abbreviations the muscle names use (gs, ta, va, ...).
bool is_muscle_abbreviation(std::string_view abbrev);

// "muscle[r_gs]" once the name is known, else "muscle[<index>]" (0-based, as toml++ paths).
std::string muscle_path(const Muscle& m, std::size_t index);

}  // namespace stance::config::detail
