# The offline design room (issue 12): stance-design and the library its subcommands share.
# Only this room links pagmo (and, in its subrooms, MPI and the least-squares solver).
find_package(pagmo REQUIRED)  # Debian libpagmo-dev: pagmo-config.cmake, target Pagmo::pagmo
find_package(OpenSSL REQUIRED)

add_library(stance_design STATIC
  cop_objective.cpp
  file_digest.cpp
  problem_file.cpp
  provenance_text.cpp
  tune_bfe.cpp
  tune_checkpoint.cpp
  tune_command.cpp
  tune_evolution.cpp
  tune_problem.cpp)
target_link_libraries(stance_design PUBLIC
  stance_app stance_config Pagmo::pagmo CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json
  tomlplusplus::tomlplusplus OpenSSL::Crypto Threads::Threads stance_warnings)

add_executable(stance-design main.cpp)
target_link_libraries(stance-design PRIVATE stance_design stance_warnings)

# `mpirun -np N stance-design tune`: the MPI batch evaluator of design/mpi/ (main.cpp's hooks).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/mpi/CMakeLists.txt)
  target_link_libraries(stance-design PRIVATE stance_design_mpi)
  target_compile_definitions(stance-design PRIVATE STANCE_DESIGN_MPI)
endif()

foreach(sub identify mpi calibrate delay_margin joint)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${sub}/CMakeLists.txt)
    add_subdirectory(${sub})
  endif()
endforeach()
