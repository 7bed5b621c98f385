# Subject profiles and site limits: TOML in, validated plain data (config/profile.hpp) out.
add_library(stance_config STATIC
  describe.cpp
  joint_network_file.cpp
  joint_network_file_write.cpp
  limits.cpp
  load.cpp
  load_profile.cpp
  model_bounds.cpp
  muscles.cpp
  perturbation_set.cpp
  profile.cpp
  toml_reader.cpp
  temporary_file.cpp
  write_profile.cpp)
target_link_libraries(stance_config
  PUBLIC stance_core stance_warnings
  PRIVATE tomlplusplus::tomlplusplus fmt::fmt)
# Where limits.toml and subjects/ are found when neither an env var nor a path says otherwise.
target_compile_definitions(stance_config PRIVATE STANCE_CONFIG_DIR="${STANCE_CONFIG_DIR}")
# Which subject and electrodes a profile describes, as a SHA-256 (config/identity_hash.hpp).
target_sources(stance_config PRIVATE identity_hash.cpp)
target_link_libraries(stance_config PRIVATE stance_sha256)
