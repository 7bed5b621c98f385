#pragma once
// Noise both simulated subjects (rung 1 sim/world.hpp, rung 2 sim/mujoco/mujoco_subject.hpp)
// share, so that the rungs differ in their mechanics only.
namespace stance::sim::noise {

// The internal postural disturbance (seed 002 §II): uniform noise held 0.1 s, 5 Hz first-order
// low pass. Gain 1.15 N*m makes its extremes ~+-2 N*m at the ankles, seed 002's figure. The
// hip and the coronal plane get noise of the same kind; their sizes are our assumption (half
// at the hip, the same in the coronal plane).
constexpr double kAnkleNoiseNm = 1.15;
constexpr double kHipNoiseNm = 0.6;
constexpr double kCoronalNoiseNm = 1.15;

// Sensor noise (1 sigma, per sample) at sensor_noise_scale 1. Force plates (seed 001: AMTI
// biomechanics platforms): a few newtons and fractions of a newton-metre, i.e. ~0.3 mm of CoP
// noise per foot under a standing load. Walker handle load cells (AMTI MCW-500): 0.5 N.
// Joint angles: the profile's [joint_sensors] (config/profile.hpp JointSensorModel).
constexpr double kPlateForceN = 0.8;
constexpr double kPlateVerticalN = 1.5;
constexpr double kPlateMomentNm = 0.1;
constexpr double kPlateFreeMomentNm = 0.05;
constexpr double kHandleN = 0.5;

// Random streams derived from SimOptions::seed (derive_seed's stream numbers).
constexpr unsigned kAnkleStream = 1, kHipStream = 2, kCoronalStream = 3, kSensorStream = 4;

}  // namespace stance::sim::noise
