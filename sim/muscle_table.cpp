#include "sim/muscle_table.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace stance::sim {

namespace {

using D = MuscleDof;

// The groups and their peak moments: core/muscle_strength.hpp (shared with control/'s body
// model; every number and its source is there).

// Linear approximations, clamped to [0, 1], of the isometric moment-angle curves of the lower
// limb (shapes after Anderson, Madigan & Nussbaum 2007, J Biomech 40:3105, "Maximum voluntary
// joint torque as a function of joint angle and angular velocity"): each muscle is strongest
// lengthened and weak shortened. Two choices matter for standing and are ours:
// - knee extensors give 0.6 of peak at full extension: seed 000 §III.D notes knee moments were
//   small "because the knees were generally held in hyper-extension where vastii
//   length-tension properties limited force output";
// - hip extensors give 0.4 at neutral and nothing at 20 deg of hyperextension (hip extension
//   range ~20 deg): with the hip's passive end-range stop (joint_moments.cpp) the stimulated
//   extensors then hold the hips slightly hyperextended instead of folding the subject
//   backwards, as seed 000 §II.F reports for maximal stimulation ("< 5 deg into
//   hyper-extension").
}  // namespace

AngleCurve angle_curve(MuscleDof dof, bool positive_moment) {
  switch (dof) {
    case D::ankle_pf: return positive_moment ? AngleCurve{0.75, 0.9} : AngleCurve{0.8, 0.8};
    case D::knee_ext: return positive_moment ? AngleCurve{0.6, 0.8} : AngleCurve{0.7, 0.5};
    case D::hip_ext: return positive_moment ? AngleCurve{0.4, 1.15} : AngleCurve{0.7, 0.6};
    // The lumbar joint is lumped into the hip, so the trunk extensors' length follows the
    // lumbar spine, which barely moves in standing: a flat curve.
    case D::trunk_ext: return positive_moment ? AngleCurve{0.8, 0.3} : AngleCurve{0.8, 0.3};
    case D::hip_abd: return AngleCurve{0.8, 0.6};
    case D::trunk_lateral: return AngleCurve{1.0, 0.0};
    case D::count: break;
  }
  return AngleCurve{1.0, 0.0};
}

const MuscleGroup& muscle_group(std::string_view abbrev) {
  const MuscleGroup* g = find_muscle_group(abbrev);
  if (g == nullptr) {
    throw std::invalid_argument("simulated subject: muscle abbreviation '" + std::string(abbrev) +
                                "' is not one of seed 001 Table 2's (gs ta va vl am gx sm le "
                                "te rf gm ab ip tf sa ql)");
  }
  return *g;
}

double electrode_fraction(std::string_view abbrev, config::Electrode electrode) {
  const MuscleGroup* g = find_muscle_group(abbrev);
  if (g == nullptr) return 1.0;
  const ElectrodeShare& share = g->electrode_share;
  switch (electrode) {
    case config::Electrode::nerve_cuff: return share.nerve_cuff;
    case config::Electrode::surface: return share.surface;
    case config::Electrode::intramuscular:
    case config::Electrode::epimysial: return share.implanted;
  }
  return 1.0;
}

double moment_angle_factor(MuscleDof dof, bool positive_moment, double lengthening_rad) {
  return angle_curve(dof, positive_moment).factor(lengthening_rad);
}

}  // namespace stance::sim
