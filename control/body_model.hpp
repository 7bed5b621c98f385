#pragma once
// The controllers' own model of the standing body (design.md "Controllers": control/ has its
// own body model built from the profile and never sees sim/): segment masses, lengths and
// centres of mass from the subject's mass and stature by de Leva 1996 Table 4 (the table rung 2
// uses, core/anthropometric_tables.hpp), and the gravity moment each of the 9 feedback DOF
// (core/sensors.hpp Joint) must supply to hold a posture, both feet flat on the ground. It is
// what seed 002 (002_3be28fffbd852206.txt) §IV.A's gravity compensator needs.
//
// Kinematic simplifications (the price of a model a tick can evaluate in closed form):
// - Sagittal: each leg is an open chain foot (flat, fixed) - ankle - shank - knee - thigh - hip,
//   carrying its own shank and thigh and half the pelvis and HAT, placed by its own joint
//   angles (exact for a symmetric posture; an asymmetric one puts the upper body where each
//   leg alone would). Segment angles: shank forward tilt = -ankle_pf, thigh = shank +
//   knee_fe, pelvis = thigh - hip_fe; the HAT's tilt is trunk_pitch itself, which the sensors
//   report as the HAT's absolute extension from vertical (its forward tilt = -trunk_pitch).
// - The HAT is rigid with both arms hanging from the shoulders (the walker's support is not
//   known to the controller; it is part of what the feedback corrects). The feet carry no
//   moment at the ankle (they rest on the ground).
// - Frontal: the legs and pelvis form a parallelogram (feet fixed, pelvis kept level, ankle
//   inversion/eversion passive, as seed 002 §IV.A assumes): one sway mode in which both legs
//   tilt by beta (hips toward -y of the ankles), d(l_hip_ab) = +d beta, d(r_hip_ab) = -d beta.
//   A leg's tilt is read from its own hip angle (left beta = l_hip_ab, right beta =
//   -r_hip_ab); a point of it at height z above its ankle moves z sin(beta) sideways. The sway
//   mode's gravity generalised force Q = dV/d beta is split equally: l_hip_ab gets Q/2,
//   r_hip_ab -Q/2. Legs spread symmetrically (both hips abducted) need nothing: with the feet
//   fixed that is not a mobility, the ground holds it.
// - Statically indeterminate shares (two hips holding one pelvis, two legs sharing the upper
//   body) are split equally; gravity_moments_on() moves a passive partner's share to the
//   active one for the two pairs that act in parallel on the pelvis (hip F/E, hip Ab/Ad). An
//   inactive ankle or knee (seed 002 Table 2 Cases I-IV) is not redistributed: that needs the
//   closed chain's inverse (Nakamura), which this model does not carry.
#include <array>

#include "control/joint_vector.hpp"
#include "core/sensors.hpp"

namespace stance::control {

// One leg-side segment (or the HAT) as the controller sees it: mass, length from its lower
// joint to its upper one, and its centre of mass's distance above the lower joint along it.
struct ModelSegment {
  double mass_kg = 0.0;
  double length_m = 0.0;
  double com_from_lower_m = 0.0;
};

struct BodySegments {
  double mass_kg = 0.0;
  double height_m = 0.0;
  double ankle_z_m = 0.0;  // ankle above the floor, upright
  ModelSegment shank;      // ankle (LMAL) to knee (KJC)
  ModelSegment thigh;      // knee to hip (HJC)
  ModelSegment pelvis;     // hips (MIDH) to lumbar joint (OMPH): de Leva's lower trunk
  ModelSegment hat;        // from the lumbar joint: trunk, head, hanging arms (length unused: 0)
  ModelSegment foot;       // for the mass balance only; no moment at the ankle
  double hip_separation_m = 0.0;
  double total_mass_kg() const;  // both legs, feet, pelvis, HAT (= mass_kg up to rounding)
};

// Throws std::invalid_argument naming subject.mass_kg or subject.height_m unless both are
// finite and > 0.
BodySegments body_segments_from(double mass_kg, double height_m);

class BodyModel {
 public:
  explicit BodyModel(const BodySegments& segments) : s_(segments) {}
  BodyModel(double mass_kg, double height_m) : s_(body_segments_from(mass_kg, height_m)) {}

  // The moment (N m, each DOF's positive sense: extension / plantarflexion / abduction) the
  // muscles must make at each of the 9 DOF to hold the posture `angle` (rad) against gravity,
  // with the equal shares of the header comment. Upright (all zero) gives all zero.
  JointVector gravity_moments(const JointVector& angle) const;

  // As gravity_moments(), for a controller acting only on `active`: a passive hip's share
  // (F/E or Ab/Ad) goes to the other hip of the pair when that one is active; every inactive
  // DOF gets 0.
  JointVector gravity_moments_on(const JointVector& angle, const JointMask& active) const;

  const BodySegments& segments() const { return s_; }

 private:
  BodySegments s_;
};

}  // namespace stance::control
