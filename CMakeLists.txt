cmake_minimum_required(VERSION 3.25)
project(stance VERSION 0.1.0 LANGUAGES CXX)

# Release unless the caller says otherwise: the project must build warning-free in it.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(STANCE_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(STANCE_TSAN "Build with ThreadSanitizer" OFF)
option(STANCE_BENCHMARKS "Build the Google Benchmark programs" ON)

if(STANCE_SANITIZE AND STANCE_TSAN)
  message(FATAL_ERROR "STANCE_SANITIZE and STANCE_TSAN cannot be combined")
endif()
if(STANCE_SANITIZE)
  # GCC 12 reports -Wmaybe-uninitialized false positives inside <regex> and <functional> when
  # the sanitizers instrument them; kept as a warning there, an error everywhere else.
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined
                      -Wno-error=maybe-uninitialized)
  add_link_options(-fsanitize=address,undefined)
endif()
if(STANCE_TSAN)
  # As for ASan above: GCC 12 at the sanitizer builds' -O1 reports -Wmaybe-uninitialized false
  # positives (std::optional members); a warning there, an error everywhere else.
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer -Wno-error=maybe-uninitialized)
  add_link_options(-fsanitize=thread)
endif()

# All dependencies are Debian packages (scripts/bootstrap installs them).
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json REQUIRED)
find_package(GTest REQUIRED)
find_package(Threads REQUIRED)
if(STANCE_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()

# Project code is warning-free: every room links this.
add_library(stance_warnings INTERFACE)
target_compile_options(stance_warnings INTERFACE -Wall -Wextra -Werror -Wshadow -Wnon-virtual-dtor)
target_include_directories(stance_warnings INTERFACE ${PROJECT_SOURCE_DIR})

# Where the installed-or-source config directory is: used to find limits.toml and
# subject profiles by name when no path is given.
set(STANCE_CONFIG_DIR "${PROJECT_SOURCE_DIR}/config")

enable_testing()

# Rooms of design.md, in dependency order.
foreach(room core config control safety states protocol drivers drivers/socketcan sim sim/mujoco sim/fault_injection sim/can_devices telemetry app design tests bench)
  if(room STREQUAL "bench" AND NOT STANCE_BENCHMARKS)
    continue()
  endif()
  if(EXISTS "${PROJECT_SOURCE_DIR}/${room}/CMakeLists.txt")
    add_subdirectory(${room})
  endif()
endforeach()
