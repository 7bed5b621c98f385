#include "sim/muscle_table.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace stance::sim {

namespace {

using D = MuscleDof;

// Peak isometric joint moments of stimulated paralysed muscle, per side, N*m.
// Primary source: seed 000 (000_cc065218b069bf0a.txt) Table I, "SCI Joint Moment (N-m) from
// [28]" (Kobetic et al. 1994, maximal stimulated moments in complete thoracic SCI): ankle
// plantarflexion 55 (soleus + gastrocnemius), dorsiflexion 15 (TA), knee extension 80 (vasti),
// hip extension 63 (shared by GX, AM, SM), hip adduction 30 (AM, SM), hip abduction 44 (GM),
// trunk extension 70 (erector spinae, both sides). We read each Table I figure as the joint's
// total on one side and share it between the muscles Table I lists for it:
// - hip extension 63 = GX 28 + AM 19 + SM 16, roughly by physiological cross-section
//   (gluteus maximus the largest hip extensor);
// - GS: the whole 55 when a nerve cuff on the tibial nerve recruits the triceps surae (S2,
//   seed 001 §2.1); an intramuscular or epimysial electrode in one head recruits only that
//   head (S1: lateral gastrocnemius), ~12 % of the group's physiological cross-section
//   (Ward et al. 2009, Clin Orthop Relat Res 467:1074: soleus 51.8, medial gastrocnemius
//   21.1, lateral gastrocnemius 9.7 cm^2), a surface electrode both gastrocnemius heads
//   (~37 %) (electrode_fraction()); knee flexion a fifth of the plantarflexion moment;
// - VL alone (S1) gives half of the vasti's 80;
// - LE gives half of the erector spinae's 70 per side.
// Muscles Table I does not list (surface RF, TE, AB; IP, TF, SA, QL of S2) get moments of the
// same order as their neighbours, smaller for surface stimulation, which recruits less of a
// deep muscle through skin and fat; these are assumptions, marked "assumed".
constexpr std::array<MuscleGroup, 16> kGroups{{
    {"gs", "gastrocnemius / triceps surae", {{{D::ankle_pf, 55.0}, {D::knee_ext, -11.0}}}, 2},
    {"ta", "tibialis anterior", {{{D::ankle_pf, -15.0}}}, 1},
    {"va", "vasti (VL + VI + VM)", {{{D::knee_ext, 80.0}}}, 1},
    {"vl", "vastus lateralis", {{{D::knee_ext, 40.0}}}, 1},
    {"am", "adductor magnus", {{{D::hip_ext, 19.0}, {D::hip_abd, -15.0}}}, 2},
    {"gx", "gluteus maximus", {{{D::hip_ext, 28.0}}}, 1},
    // Table I lists SM for hip adduction too; its share of the 30 is small.
    {"sm", "semimembranosus", {{{D::hip_ext, 16.0}, {D::hip_abd, -5.0}, {D::knee_ext, -15.0}}},
     3},
    {"le", "lumbar erector spinae", {{{D::trunk_ext, 35.0}}}, 1},
    {"te", "thoracic erector spinae (surface, assumed)", {{{D::trunk_ext, 20.0}}}, 1},
    {"rf", "rectus femoris (surface, assumed)", {{{D::hip_ext, -20.0}, {D::knee_ext, 15.0}}}, 2},
    {"gm", "gluteus medius", {{{D::hip_abd, 44.0}}}, 1},
    {"ab", "adductor brevis (surface, assumed)", {{{D::hip_abd, -10.0}}}, 1},
    {"ip", "iliopsoas (assumed)", {{{D::hip_ext, -30.0}}}, 1},
    // Seed 001 §2.1 lists TF among S2's knee flexors; anatomically it flexes and abducts the hip.
    {"tf", "tensor fasciae latae (assumed)",
     {{{D::hip_ext, -10.0}, {D::hip_abd, 10.0}, {D::knee_ext, -5.0}}}, 3},
    {"sa", "sartorius (assumed)", {{{D::hip_ext, -10.0}, {D::knee_ext, -5.0}}}, 2},
    // Lateral trunk bend has no degree of freedom in the two-plane model (pelvis and trunk are
    // one body), so QL's moment is internal there; it is kept so its activation is reported.
    {"ql", "quadratus lumborum (assumed)", {{{D::trunk_lateral, 20.0}}}, 1},
}};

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
  const auto it = std::find_if(kGroups.begin(), kGroups.end(),
                               [&](const MuscleGroup& g) { return g.abbrev == abbrev; });
  if (it == kGroups.end()) {
    throw std::invalid_argument("simulated subject: muscle abbreviation '" + std::string(abbrev) +
                                "' is not one of seed 001 Table 2's (gs ta va vl am gx sm le "
                                "te rf gm ab ip tf sa ql)");
  }
  return *it;
}

double electrode_fraction(std::string_view abbrev, config::Electrode electrode) {
  if (abbrev == "gs") {
    switch (electrode) {
      case config::Electrode::nerve_cuff: return 1.0;
      case config::Electrode::surface: return 0.37;
      case config::Electrode::intramuscular:
      case config::Electrode::epimysial: return 0.12;
    }
  }
  return 1.0;
}

double moment_angle_factor(MuscleDof dof, bool positive_moment, double lengthening_rad) {
  return angle_curve(dof, positive_moment).factor(lengthening_rad);
}

}  // namespace stance::sim
