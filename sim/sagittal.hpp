#pragma once
// Sagittal ankle-hip double inverted pendulum (design.md "Simulated subject", rung 1): both
// legs together as one rigid link (knees locked, seed 001 §2.6.1) pivoting at the ankles over
// feet fixed to the floor, and the head-arms-trunk (HAT, pelvis included) pivoting at the
// hips. Angles are absolute, from vertical, forward positive (a rotation about +y carries +z
// toward +x). Coordinates: h = x from the ankles, v = z from the floor.
#include "sim/anthropometry.hpp"
#include "sim/plane.hpp"

namespace stance::sim {

struct SagittalState {
  double leg = 0.0;  // leg lean: ankle dorsiflexion
  double hat = 0.0;  // HAT pitch; hip flexion = hat - leg
  double leg_rate = 0.0;
  double hat_rate = 0.0;
  double hip_flexion() const { return hat - leg; }
  double hip_flexion_rate() const { return hat_rate - leg_rate; }
};

struct SagittalLoads {
  double ankle_torque = 0.0;  // on the legs from the feet, + forward (dorsiflexing moment)
  double hip_torque = 0.0;    // on the HAT from the legs, + forward (flexing); legs get -hip
  PlaneVec shoulder_force{};  // external forces on the HAT
  PlaneVec waist_force{};
};

struct SagittalAccel {
  double leg = 0.0;
  double hat = 0.0;
};

class SagittalModel {
 public:
  // `waist_above_hip`: where the perturbation belt pulls (seed 001 §2.6.2: "close to the
  // center of mass ... a weight-lifting belt worn around the waist").
  SagittalModel(const Anthropometry& a, double waist_above_hip);

  SagittalAccel accelerations(const SagittalState& s, const SagittalLoads& loads) const;

  PlaneVec leg_com(const SagittalState& s) const;
  PlaneVec hip(const SagittalState& s) const;
  PlaneVec hat_com(const SagittalState& s) const;
  PlaneVec shoulder(const SagittalState& s) const;
  PlaneVec waist(const SagittalState& s) const;
  // Centre of mass of legs + HAT (the moving bodies; the feet stay on the floor).
  PlaneVec moving_com(const SagittalState& s) const;
  PlaneVec moving_com_velocity(const SagittalState& s) const;
  // Sum of m * a over legs + HAT.
  PlaneVec momentum_rate(const SagittalState& s, const SagittalAccel& acc) const;

  // Generalised forces (on leg, on HAT) of an external force at a point `above_hip` on the
  // HAT's axis.
  void generalised(const SagittalState& s, double above_hip, PlaneVec force, double& on_leg,
                   double& on_hat) const;
  // Gravity's generalised forces (destabilising: + for a forward lean).
  void gravity(const SagittalState& s, double& on_leg, double& on_hat) const;

  double moving_mass() const { return legs_mass_ + hat_mass_; }
  double shoulder_above_hip() const { return shoulder_; }
  double waist_above_hip() const { return waist_; }
  double ankle_height() const { return ankle_z_; }
  double leg_length() const { return leg_length_; }
  double hat_com_above_hip() const { return hat_com_; }
  double energy(const SagittalState& s) const;  // kinetic + potential, for tests

 private:
  struct SinCos {
    double sin = 0.0, cos = 1.0;
  };
  // Speed only, never the result: a physics step takes the sine and cosine of the same leg
  // and HAT angles about twenty times (dynamics, momentum, walker errors, truth, fall checks).
  // Each memo hands back the last values for the same bit pattern of its angle, which are
  // the values std::sin and std::cos would return again (sim/README.md "Speed"). Not safe
  // for concurrent calls on one model: each World owns its model and steps it from one thread.
  struct TrigMemo {
    bool valid = false;
    double angle = 0.0;
    SinCos value{};
  };
  static SinCos trig(TrigMemo& memo, double angle);
  SinCos leg_trig(double leg) const { return trig(leg_memo_, leg); }
  SinCos hat_trig(double hat) const { return trig(hat_memo_, hat); }

  double ankle_z_, leg_length_, legs_mass_, legs_com_, legs_inertia_ankle_;
  double hat_mass_, hat_com_, hat_inertia_com_, shoulder_, waist_;
  mutable TrigMemo leg_memo_, hat_memo_, relative_memo_;
};

}  // namespace stance::sim
