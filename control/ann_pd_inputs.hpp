#pragma once
// Seed 000 (000_cc065218b069bf0a.txt) eq 4, §II.H: the ANN-PD controller's nine network inputs
//   ANNInput_i = K_P,i * theta_i + K_D,i * theta_dot_i
// where theta_i and theta_dot_i are the joint's position and velocity *errors*: the position
// error is §II.B's  delta theta_R = theta_R - theta  (the setpoint posture minus the measured
// angle, the same sign the network was trained on), and the velocity error drives the angular
// velocity to zero (§II.H: "derivative joint-feedback to drive angular velocities to zero"),
// i.e. 0 - theta_dot. So, per DOF in core/sensors.hpp's Joint order (seed 000's order),
//   input_i = Kp_i * (theta_R_i - theta_i) + Kd_i * (0 - theta_dot_i)      [rad]
// Kp is unitless and Kd in s (seed 000 Table III), bounded 0-20 by the profile loader.
// Pure and allocation-free; a non-finite sample gives a non-finite input (sensor validity is
// the supervisor's, not this function's, to judge).
#include <array>

#include "control/joint_vector.hpp"
#include "core/sensors.hpp"

namespace stance::control {

struct AnnPdGains {
  JointVector kp{};  // unitless
  JointVector kd{};  // s
};

// delta theta_R = theta_R - theta per DOF, rad (seed 000 §II.B); what telemetry records as
// joint_err_<dof>_rad.
JointVector joint_angle_errors(const JointSample& sample, const JointVector& setpoint_rad);

// Eq 4's inputs, rad.
JointVector ann_pd_inputs(const JointSample& sample, const JointVector& setpoint_rad,
                          const AnnPdGains& gains);

}  // namespace stance::control
