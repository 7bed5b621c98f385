#pragma once
// Physiological bounds on the simulated subject's free model parameters (config/
// model_bounds.toml): the [upper_extremity] keys and each [[muscle]]'s strength_scale. The
// loader refuses a profile outside them; stance-design identify fits and tune varies the arm
// model within them. Not site limits: limits.toml is hardware and electrode safety.
#include <array>
#include <filesystem>
#include <map>
#include <string>
#include <string_view>

#include "config/profile.hpp"

namespace stance::config {

struct ModelBound {
  double min = 0.0;  // inclusive
  double max = 0.0;  // inclusive
  std::string source;  // why, quoted in error messages
  bool contains(double v) const { return v >= min && v <= max; }
};

struct ModelBounds {
  ModelBound delay_s;
  ModelBound kp_n_per_m;
  ModelBound ki_n_per_m_s;
  ModelBound kd_n_s_per_m;
  ModelBound intrinsic_stiffness_n_per_m;
  ModelBound intrinsic_damping_n_s_per_m;
  ModelBound force_cap_bw;
  ModelBound strength_scale;  // muscles without a bound of their own
  // By muscle abbreviation ("gm", "ta", ...: the <abbrev> of <side>_<abbrev>[_<n>]).
  std::map<std::string, ModelBound> strength_scale_by_muscle;
  std::string source_file;

  // The bound on `muscle_name`'s strength_scale (e.g. "r_gm_2" -> by_muscle "gm" if given).
  const ModelBound& strength_bound(std::string_view muscle_name) const;
  // The arm models at the corners of the bounds: every gain and impedance at its maximum and
  // the delay at its minimum; and the reverse. force_cap_bw stays at its default in both: it
  // is how much force the arms can give (strength), not how stiffly they respond, and at its
  // 3 % BW floor the simulated S1 cannot stand at baseline whatever the arms' impedance.
  UpperExtremityModel stiffest_upper_extremity() const;
  UpperExtremityModel most_compliant_upper_extremity() const;
  // "must be in [min, max] <unit> (<source_file>: <source>)"
  std::string rule(const ModelBound& b, std::string_view unit) const;
};

// The seven [upper_extremity] keys, in file order, with their field, bound and unit: one list
// for the loader, the writer, describe() and stance-design's parameter vectors.
struct UpperExtremityKey {
  std::string_view name;  // as in the profile, e.g. "kp_n_per_m"
  double UpperExtremityModel::*value;
  ModelBound ModelBounds::*bound;
  std::string_view unit;
};
const std::array<UpperExtremityKey, 7>& upper_extremity_keys();

// Reads and validates model_bounds.toml: every key above present, finite, 0 <= min < max,
// and today's defaults (UpperExtremityModel{}, strength_scale 1) inside every range. Throws
// ConfigError naming the file, key, value and rule (a missing file included).
ModelBounds load_model_bounds(const std::filesystem::path& file);

// model_bounds.toml in the config directory that holds the profile (the directory above
// subjects/) if there is one there, else in default_config_dir(); like limits.toml, so a
// copied config tree carries its own bounds. The bounds are physiology, not site data, so
// `--limits FILE` does not move them.
std::filesystem::path resolve_model_bounds_path(const std::filesystem::path& profile_path);

}  // namespace stance::config
