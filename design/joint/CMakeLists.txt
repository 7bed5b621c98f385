# stance-design joint, step 3 (seed 000 §II.D): Levenberg-Marquardt training of the joint-feedback
# network on posture data, its 70/20/10 split and Table IV's statistics.
find_package(Ceres REQUIRED)
add_library(stance_design_joint STATIC
  data_split.cpp
  fit_statistics.cpp
  network_initialisation.cpp
  network_residual.cpp
  network_training.cpp
  training_data.cpp)
target_link_libraries(stance_design_joint PUBLIC stance_control Eigen3::Eigen Ceres::ceres stance_warnings)
