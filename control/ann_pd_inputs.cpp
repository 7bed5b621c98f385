#include "control/ann_pd_inputs.hpp"

namespace stance::control {

JointVector joint_angle_errors(const JointSample& sample, const JointVector& setpoint_rad) {
  JointVector err{};
  for (std::size_t i = 0; i < kJointCount; ++i) err[i] = setpoint_rad[i] - sample.angle[i];
  return err;
}

JointVector ann_pd_inputs(const JointSample& sample, const JointVector& setpoint_rad,
                          const AnnPdGains& gains) {
  const JointVector angle_error = joint_angle_errors(sample, setpoint_rad);
  JointVector input{};
  for (std::size_t i = 0; i < kJointCount; ++i) {
    const double rate_error = 0.0 - sample.velocity[i];  // reference velocity is zero
    input[i] = gains.kp[i] * angle_error[i] + gains.kd[i] * rate_error;
  }
  return input;
}

}  // namespace stance::control
