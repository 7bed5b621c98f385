#pragma once
// Loading and validating profiles and site limits. Every bad value is reported with the file,
// the key path, the value and the rule it broke; all problems in a file are collected before
// throwing, so an operator fixes them in one pass. Nothing half-loaded escapes.
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "config/profile.hpp"

namespace stance::config {

struct ModelBounds;  // config/model_bounds.hpp

struct ConfigProblem {
  std::string file;
  std::string key;    // dotted path, e.g. "muscle[3].p_max_us"
  std::string value;  // as written, or "(missing)"
  std::string rule;   // what it must satisfy
  std::string message() const;  // "<file>: <key> = <value>: <rule>"
};

class ConfigError : public std::runtime_error {
 public:
  explicit ConfigError(std::vector<ConfigProblem> problems);
  const std::vector<ConfigProblem>& problems() const { return problems_; }

 private:
  std::vector<ConfigProblem> problems_;
};

// The directory holding limits.toml and subjects/ (the source tree's config/ unless the
// STANCE_CONFIG_DIR environment variable says otherwise).
std::filesystem::path default_config_dir();

// `name_or_path` is a profile name ("S1", looked up in <config dir>/subjects/) or a path.
std::filesystem::path resolve_profile_path(const std::string& name_or_path);

// Limits file: `limits_path` if given, else limits.toml in the config directory that holds
// the profile (the directory above subjects/), else the default config directory.
std::filesystem::path resolve_limits_path(const std::filesystem::path& profile_path,
                                          const std::filesystem::path& limits_path = {});

SiteLimits load_limits(const std::filesystem::path& file);  // throws ConfigError
// The model keys ([upper_extremity], strength_scale) are checked against `bounds`
// (config/model_bounds.hpp); the two-argument form loads them from
// resolve_model_bounds_path(file), and a missing or malformed bounds file is a ConfigError.
Profile load_profile(const std::filesystem::path& file, const SiteLimits& limits,
                     const ModelBounds& bounds);
Profile load_profile(const std::filesystem::path& file, const SiteLimits& limits);

// Resolve + load both; the usual entry point for the executables.
Profile load_profile_by_name(const std::string& name_or_path,
                             const std::filesystem::path& limits_path = {});

// Human-readable description of what was loaded (for `stance check-config`).
std::string describe(const Profile& p);

}  // namespace stance::config
