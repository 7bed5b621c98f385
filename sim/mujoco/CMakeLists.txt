# Rung 2 of design.md's "Simulated subject": the 3-D musculoskeletal model on MuJoCo
# (Debian libmujoco-dev 2.2.2; its CMake config needs libqhull-dev, which it does not pull in).
find_package(mujoco REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
add_library(stance_sim_mujoco STATIC
  arm_scaled_moments.cpp
  engine.cpp
  engine_messages.cpp
  foot_wrench.cpp
  mjcf_model.cpp
  moment_arms.cpp
  mujoco_pose.cpp
  mujoco_sensors.cpp
  mujoco_subject.cpp
  perturbation_runner.cpp
  segment_parameters.cpp)

target_link_libraries(stance_sim_mujoco PUBLIC stance_sim stance_config Threads::Threads PRIVATE mujoco::mujoco Eigen3::Eigen stance_warnings)

# sim::make_subject: either rung, as SimOptions::model says (sim/make_subject.hpp).
add_library(stance_subjects STATIC ../make_subject.cpp)
target_link_libraries(stance_subjects PUBLIC stance_sim PRIVATE stance_sim_mujoco stance_warnings)
