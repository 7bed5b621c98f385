#pragma once
// The regression tables that scale a body from its mass and stature, shared by the 3-D simulated
// subject (sim/mujoco/segment_parameters.cpp) and the controllers' own body model
// (control/body_model.cpp), which may not see sim/. Pure data, no arithmetic beyond the
// scaling rule each table states.
//
// Segments: de Leva, "Adjustments to Zatsiorsky-Seluyanov's segment inertia parameters",
// J Biomech 29:1223-1230 (1996), Table 4 (males: mean stature 1741 mm, mass 73.0 kg). Masses
// scale with body mass, lengths with stature; radii of gyration are fractions of the segment's
// length. The profile has no sex, so the male table serves every subject (de Leva's female
// masses differ by under 1.5 % of body mass per segment: thigh 14.78 vs 14.16 %, trunk 42.57 vs
// 43.46 %).
//
// Heights de Leva does not give (ankle above the floor, shoulder height, the foot's width and
// the ankle's place along it) are Winter 2009 Fig. 4.1's as fractions of stature; the hip
// joint centres' separation is Bell, Pedersen & Brand 1990's, as rung 1 uses
// (sim/anthropometry.cpp), so every body model puts the ankles, hips and shoulders alike.
namespace stance::anthropometry {

// One row of de Leva 1996 Table 4: length (mm, at stature 1741 mm), mass (% of body mass),
// centre of mass (% of length from the first landmark), radii of gyration (% of length) about
// the sagittal (ML), transverse (AP) and longitudinal axes.
struct DeLevaSegment {
  double length_mm, mass_pct, com_pct, r_sagittal_pct, r_transverse_pct, r_longitudinal_pct;
};
inline constexpr double kDeLevaStatureMm = 1741.0;
inline constexpr DeLevaSegment kHead{242.9, 6.94, 50.02, 30.3, 31.5, 26.1};        // VERT-CERV
inline constexpr DeLevaSegment kUpperTrunk{242.1, 15.96, 50.66, 50.5, 32.0, 46.5};   // CERV-XYPH
inline constexpr DeLevaSegment kMiddleTrunk{215.5, 16.33, 45.02, 48.2, 38.3, 46.8};  // XYPH-OMPH
inline constexpr DeLevaSegment kLowerTrunk{145.7, 11.17, 61.15, 61.5, 55.1, 58.7};   // OMPH-MIDH
inline constexpr DeLevaSegment kUpperArm{281.7, 2.71, 57.72, 28.5, 26.9, 15.8};      // SJC-EJC
inline constexpr DeLevaSegment kForearm{268.9, 1.62, 45.74, 27.6, 26.5, 12.1};       // EJC-WJC
inline constexpr DeLevaSegment kHand{86.2, 0.61, 79.00, 62.8, 51.3, 40.1};           // WJC-MET3
inline constexpr DeLevaSegment kThigh{422.2, 14.16, 40.95, 32.9, 32.9, 14.9};        // HJC-KJC
inline constexpr DeLevaSegment kShank{434.0, 4.33, 44.59, 25.5, 24.9, 10.3};         // KJC-LMAL
inline constexpr DeLevaSegment kFoot{258.1, 1.37, 44.15, 25.7, 24.5, 12.4};          // HEEL-TTIP

// Winter 2009 Fig. 4.1, fractions of stature H.
inline constexpr double kAnkleHeightPerStature = 0.039;     // lateral malleolus above the floor
inline constexpr double kShoulderHeightPerStature = 0.818;  // glenohumeral joint
inline constexpr double kFootWidthPerStature = 0.055;
inline constexpr double kBiacromialPerStature = 0.259;
// ~4 cm on each side from the acromion to the glenohumeral joint centre (assumed), 8 cm for
// both: the shoulder joints are kBiacromialPerStature H - kAcromionsToShoulderJointsM apart.
inline constexpr double kAcromionsToShoulderJointsM = 0.08;
// The ankle ~1/4 of the foot's length ahead of the heel (Winter Fig. 4.1's foot).
inline constexpr double kHeelBehindAnklePerFootLength = 0.25;
// Bell, Pedersen & Brand 1990: hip joint centres 0.105 H apart.
inline constexpr double kHipSeparationPerStature = 0.105;

}  // namespace stance::anthropometry
