#pragma once
// Writing a complete profile that stance-design produced (a fitted or tuned subject): the
// source profile's own TOML with the fitted or tuned keys replaced and a [provenance] table.
// Written to a temporary file beside the target, loaded back with load_profile (so what is
// written is a profile `stance check-config` and `stance trial --subject` accept), then
// renamed over the target: a reader never sees half a profile, and a failure leaves nothing.
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "config/profile.hpp"

namespace stance::config {

struct ProfileOverrides {
  std::optional<PidGains> gains_ap;
  std::optional<PidGains> gains_ml;
  std::optional<UpperExtremityModel> upper_extremity;     // written as [upper_extremity]
  std::vector<std::pair<std::string, double>> strength_scales;  // muscle name, strength_scale
};

// `base` must have been loaded from a file (base.source_file). `provenance` entries are
// key, TOML value text (e.g. "\"2026-12-21\"", "0.12", "[1, 2]"); they replace any
// [provenance] the base had. Throws ConfigError naming the problem (an unknown muscle, a
// value the loader refuses, a provenance value that is not TOML) or std::runtime_error when
// the file cannot be written; in either case `out` is left as it was.
// Returns the profile as loaded back from `out`.
Profile write_profile(const Profile& base, const ProfileOverrides& overrides,
                      const Provenance& provenance, const std::filesystem::path& out);

}  // namespace stance::config
