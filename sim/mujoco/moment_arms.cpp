#include "sim/mujoco/moment_arms.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace stance::sim::mujoco {

namespace {

using D = MuscleDof;
constexpr double kRadPerDeg = std::numbers::pi / 180.0;

// Moment arms (m) at evenly spaced knots of the DOF's angle (deg, the DOF's positive sense of
// sim/muscle_table.hpp, 0 = upright reference).
//
// Source: Delp et al. 1990 (IEEE TBME 37:757) lower-limb model, geometry as distributed in
// OpenSim gait2392 (opensim-org/opensim-models, Models/Gait2392_Simbody/
// gait2392_thelen2003muscle.osim at commit 20a888b9655e, file last changed 2023-12-01: its
// muscle path points, conditional and moving points, and the knee's coupled tibial
// translation, after Delp 1990; the back joint and the erector spinae path, "ercspn", of the
// same model, whose credits base its low back on Anderson & Pandy 1999, Comput Methods Biomech
// Biomed Eng 2:201). The right side's geometry; the left is its mirror.
// Moment arms computed by central finite differences of the path length, r = -dL/dq
// (h = 1e-6 rad), every other coordinate at 0, by scripts/delp_moment_arms.py (it reads the model
// from a path the user gives; the model is not part of stance). A group's arm is its members'
// mean weighted by their maximum isometric forces (the model's), the members that cross the
// DOF only:
//   gs = soleus, medial and lateral gastrocnemius (the knee: the two gastrocnemii);
//   va = vastus medialis, intermedius, lateralis; vl = vastus lateralis;
//   am = adductor magnus 1-3; gx = gluteus maximus 1-3; gm = gluteus medius 1-3;
//   sm = semimembranosus; rf = rectus femoris; ab = adductor brevis; ip = iliacus and psoas;
//   tf = tensor fasciae latae; sa = sartorius; le, te = erector spinae (the model has one
//   lumbar erector spinae from pelvis to torso; the thoracic part, which rung 2's single
//   lumbosacral joint also sees only through that joint, takes the same path).
//
// Kept constant (no curve here, ratio 1), each for a stated reason:
// - tf on the knee: in Delp's model the tensor fasciae latae passes in front of the knee's axis
//   (+0.014 m, an extension arm, at full extension), while the table gives TF a knee flexion
//   moment after seed 001 §2.1 ("knee flexors"); a ratio of the model's arm would not describe
//   the table's action.
// - sa on the knee: Delp's sartorius arm crosses zero 3 deg from full extension (+0.0015 m at
//   0, -0.0030 m at 10 deg of flexion), so a ratio to its reference arm is meaningless.
// - ql (lateral bend): gait2392 has no quadratus lumborum; constant over the few degrees of
//   lateral bend of standing.
constexpr std::array<MomentArmCurve, 21> kCurves{{
    {"gs", D::ankle_pf, -30, 10, 8,
     {0.0338, 0.0387, 0.0428, 0.0458, 0.0476, 0.0480, 0.0470, 0.0444}},
    {"gs", D::knee_ext, -90, 5, 20,
     {-0.0135, -0.0143, -0.0151, -0.0158, -0.0165, -0.0172, -0.0178, -0.0181, -0.0182, -0.0181,
      -0.0190, -0.0199, -0.0210, -0.0222, -0.0233, -0.0234, -0.0225, -0.0217, -0.0214, -0.0217}},
    {"ta", D::ankle_pf, -30, 10, 8,
     {-0.0420, -0.0434, -0.0432, -0.0420, -0.0400, -0.0374, -0.0344, -0.0309}},
    {"va", D::knee_ext, -90, 5, 20,
     {0.0285, 0.0296, 0.0307, 0.0318, 0.0325, 0.0341, 0.0360, 0.0377, 0.0393, 0.0408,
      0.0422, 0.0435, 0.0448, 0.0458, 0.0462, 0.0458, 0.0444, 0.0440, 0.0456, 0.0387}},
    {"vl", D::knee_ext, -90, 5, 20,
     {0.0285, 0.0297, 0.0306, 0.0312, 0.0314, 0.0332, 0.0353, 0.0373, 0.0391, 0.0408,
      0.0424, 0.0439, 0.0455, 0.0466, 0.0470, 0.0462, 0.0438, 0.0423, 0.0428, 0.0344}},
    {"am", D::hip_ext, -90, 10, 12,
     {0.0424, 0.0463, 0.0491, 0.0505, 0.0504, 0.0486, 0.0449, 0.0395, 0.0323, 0.0236, 0.0138,
      0.0035}},
    {"am", D::hip_abd, -30, 10, 7, {-0.0341, -0.0443, -0.0521, -0.0577, -0.0613, -0.0631, -0.0631}},
    {"gx", D::hip_ext, -90, 10, 12,
     {0.0181, 0.0242, 0.0301, 0.0357, 0.0409, 0.0456, 0.0498, 0.0534, 0.0561, 0.0577, 0.0579,
      0.0559}},
    {"sm", D::hip_ext, -90, 10, 12,
     {0.0322, 0.0393, 0.0456, 0.0507, 0.0546, 0.0570, 0.0578, 0.0568, 0.0539, 0.0492, 0.0426,
      0.0343}},
    // Semimembranosus adducts at neutral and more so in abduction; its arm crosses zero at
    // ~18 deg of adduction, beyond which it abducts (Delp's geometry): the ratio changes sign
    // there, and so does the moment.
    {"sm", D::hip_abd, -30, 10, 7, {0.0073, 0.0010, -0.0053, -0.0114, -0.0171, -0.0222, -0.0264}},
    {"sm", D::knee_ext, -90, 5, 20,
     {-0.0305, -0.0329, -0.0350, -0.0367, -0.0381, -0.0392, -0.0399, -0.0403, -0.0404, -0.0402,
      -0.0398, -0.0390, -0.0385, -0.0384, -0.0380, -0.0372, -0.0356, -0.0337, -0.0315, -0.0292}},
    {"le", D::trunk_ext, -30, 10, 7, {0.0270, 0.0327, 0.0380, 0.0427, 0.0468, 0.0501, 0.0524}},
    {"te", D::trunk_ext, -30, 10, 7, {0.0270, 0.0327, 0.0380, 0.0427, 0.0468, 0.0501, 0.0524}},
    {"rf", D::hip_ext, -90, 10, 12,
     {-0.0322, -0.0400, -0.0461, -0.0506, -0.0532, -0.0540, -0.0533, -0.0510, -0.0473, -0.0425,
      -0.0367, -0.0301}},
    {"rf", D::knee_ext, -90, 5, 20,
     {0.0269, 0.0279, 0.0300, 0.0328, 0.0353, 0.0377, 0.0398, 0.0419, 0.0438, 0.0454,
      0.0469, 0.0483, 0.0496, 0.0503, 0.0504, 0.0497, 0.0484, 0.0484, 0.0497, 0.0443}},
    {"gm", D::hip_abd, -30, 10, 7, {0.0306, 0.0352, 0.0393, 0.0428, 0.0456, 0.0475, 0.0482}},
    {"ab", D::hip_abd, -30, 10, 7, {-0.0713, -0.0706, -0.0684, -0.0648, -0.0603, -0.0551, -0.0491}},
    {"ip", D::hip_ext, -90, 10, 12,
     {-0.0305, -0.0408, -0.0438, -0.0441, -0.0433, -0.0428, -0.0431, -0.0424, -0.0409, -0.0389,
      -0.0366, -0.0339}},
    {"tf", D::hip_ext, -90, 10, 12,
     {-0.0881, -0.0850, -0.0809, -0.0759, -0.0703, -0.0641, -0.0574, -0.0502, -0.0426, -0.0346,
      -0.0264, -0.0179}},
    {"tf", D::hip_abd, -30, 10, 7, {0.0235, 0.0324, 0.0410, 0.0492, 0.0571, 0.0645, 0.0713}},
    {"sa", D::hip_ext, -90, 10, 12,
     {-0.0728, -0.0790, -0.0823, -0.0828, -0.0809, -0.0769, -0.0710, -0.0636, -0.0549, -0.0451,
      -0.0346, -0.0234}},
}};
}  // namespace

double MomentArmCurve::at(double angle_rad) const {
  const double u = std::clamp((angle_rad / kRadPerDeg - first_deg) / step_deg, 0.0,
                              static_cast<double>(knots - 1));
  const std::size_t i = std::min(static_cast<std::size_t>(u), knots - 2);
  const double f = u - static_cast<double>(i);
  return arm_m[i] + f * (arm_m[i + 1] - arm_m[i]);
}

const MomentArmCurve* moment_arm_curve(std::string_view abbrev, MuscleDof dof) {
  const auto it = std::find_if(kCurves.begin(), kCurves.end(), [&](const MomentArmCurve& c) {
    return c.abbrev == abbrev && c.dof == dof;
  });
  return it == kCurves.end() ? nullptr : &*it;
}

ArmRatio::ArmRatio(const MomentArmCurve& curve) {
  const double reference_knot = -curve.first_deg / curve.step_deg;
  const auto k = static_cast<std::size_t>(std::lround(reference_knot));
  if (curve.knots < 2 || curve.knots > kMaxArmKnots || std::abs(reference_knot - static_cast<double>(k)) > 1e-9 ||
      k >= curve.knots || curve.arm_m[k] == 0.0) {
    throw std::logic_error("moment arms: the curve of '" + std::string(curve.abbrev) +
                           "' needs at least two knots, one of them at the reference posture (0), "
                           "with a non-zero arm there");
  }
  reference_knot_ = static_cast<double>(k);
  inv_step_ = 1.0 / (curve.step_deg * kRadPerDeg);
  last_ = curve.knots - 1;
  for (std::size_t i = 0; i < curve.knots; ++i) ratio_[i] = curve.arm_m[i] / curve.arm_m[k];
}

}  // namespace stance::sim::mujoco
