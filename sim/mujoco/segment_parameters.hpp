#pragma once
// Segment parameters of the 3-D simulated subject (rung 2) from body mass and height: the
// adjusted Zatsiorsky-Seluyanov parameters of de Leva, "Adjustments to Zatsiorsky-Seluyanov's
// segment inertia parameters", J Biomech 29:1223-1230 (1996), Table 4 (males: mean stature
// 1741 mm, mass 73.0 kg). Masses scale with body mass, lengths with stature; radii of gyration
// are fractions of the segment's length. Nine bodies as seed 000 (000_cc065218b069bf0a.txt)
// §II.A: two feet, shanks, thighs, a pelvis-lumbar segment (de Leva's lower trunk, LPT) and
// the head-arms-trunk (head, upper and middle trunk, both arms hanging, composed here).
//
// The profile has no sex, so the male table serves every subject (S1 is female; de Leva's
// female masses differ by under 1.5 % of body mass per segment: thigh 14.78 vs 14.16 %,
// trunk 42.57 vs 43.46 %). Heights that de Leva does not give (ankle above the floor, the
// ankle's place along the foot, shoulder height) are Winter 2009 Fig. 4.1's, as rung 1 uses
// (sim/anthropometry.hpp), so both rungs put the ankles, hips and shoulders alike.
#include <array>
#include <string>

#include "core/geometry.hpp"

namespace stance::sim::mujoco {

struct SegmentInertia {
  double mass_kg = 0.0;
  Vec3 com_m{};  // in the segment's frame: from its proximal joint, design axes, upright
  Vec3 inertia_kgm2{};  // principal moments about the centre of mass: x (AP), y (ML), z (long)
};

struct SegmentParameters {
  double mass_kg = 0.0;
  double height_m = 0.0;

  // Heights above the floor in upright stance.
  double ankle_z = 0.0, knee_z = 0.0, hip_z = 0.0, lumbar_z = 0.0, shoulder_z = 0.0;
  double hip_joint_separation = 0.0;  // between the hip joint centres
  double shoulder_separation = 0.0;
  double foot_length = 0.0, foot_width = 0.0;
  double heel_behind_ankle = 0.0;  // the ankle is this far ahead of the heel

  // Frames: foot from the ankle, shank from the knee, thigh from the hip, pelvis from the hip
  // line's midpoint, HAT from the lumbar joint.
  SegmentInertia foot, shank, thigh, pelvis, hat;

  double weight_n() const;
  double total_mass_kg() const;  // the nine segments' sum (= mass_kg up to rounding)
};

// Refuses, naming the profile key, a subject outside the range the scaling was derived on:
// de Leva's sample were young adults of 1.60-1.90 m; we accept 1.40-2.10 m and a body mass
// index of 15-40 kg/m^2 (outside it the segments' mass fractions, fixed by the regression,
// would put e.g. most of an obese subject's extra mass into the wrong segments).
// Throws std::invalid_argument("subject.mass_kg: ..." or "subject.height_m: ...").
SegmentParameters segment_parameters_from(double mass_kg, double height_m);

}  // namespace stance::sim::mujoco
