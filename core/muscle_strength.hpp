#pragma once
// Which joint moments each stimulated muscle group makes, and how strongly: one table shared by
// the simulated subject (sim/muscle_table.*, which adds the moment-angle and moment-velocity
// physics) and the controllers' own body model (control/body_model.*, which may not see sim/).
// One group per seed 001 Table 2 abbreviation; a profile muscle "<side>_<abbrev>[_n]" maps to
// its group on that side. Moments are for paralysed muscle under supramaximal stimulation, far
// below able-bodied maxima. Pure data: no config/, no sim/.
//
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
//   (~37 %) (ElectrodeShare); knee flexion a fifth of the plantarflexion moment;
// - VL alone (S1) gives half of the vasti's 80;
// - LE gives half of the erector spinae's 70 per side.
// Muscles Table I does not list (surface RF, TE, AB; IP, TF, SA, QL of S2) get moments of the
// same order as their neighbours, smaller for surface stimulation, which recruits less of a
// deep muscle through skin and fat; these are assumptions, marked "assumed".
#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <string_view>

namespace stance {

// The joint moment a muscle group contributes to, each positive in the anatomical sense named.
enum class MuscleDof : std::uint8_t {
  ankle_pf,       // plantarflexion
  knee_ext,       // knee extension
  hip_ext,        // hip extension (thigh vs pelvis)
  trunk_ext,      // trunk extension (the lumbar joint; rung 1 lumps it into the hip)
  hip_abd,        // hip abduction
  trunk_lateral,  // lateral bend (QL): no degree of freedom in the two-plane model
  count
};
constexpr std::size_t kMuscleDofCount = static_cast<std::size_t>(MuscleDof::count);

struct MuscleAction {
  MuscleDof dof = MuscleDof::ankle_pf;
  double max_moment_nm = 0.0;  // signed: > 0 drives the DOF's positive sense
};

// The share of the group's moments one electrode recruits, by electrode type: a nerve cuff
// recruits everything the nerve supplies, an intramuscular or epimysial electrode one muscle of
// the group, a surface electrode what lies under the skin. 1 for every group but GS.
struct ElectrodeShare {
  double nerve_cuff = 1.0;
  double implanted = 1.0;  // intramuscular or epimysial
  double surface = 1.0;
};

struct MuscleGroup {
  std::string_view abbrev;
  std::string_view name;
  std::array<MuscleAction, 3> actions{};
  std::size_t action_count = 0;
  ElectrodeShare electrode_share{};
};

namespace muscle_strength_detail {
using D = MuscleDof;
// inline: one object for the whole program, so a group's address is the same in every unit.
inline constexpr std::array<MuscleGroup, 16> kGroups{{
    {"gs", "gastrocnemius / triceps surae", {{{D::ankle_pf, 55.0}, {D::knee_ext, -11.0}}}, 2,
     {1.0, 0.12, 0.37}},
    {"ta", "tibialis anterior", {{{D::ankle_pf, -15.0}}}, 1, {}},
    {"va", "vasti (VL + VI + VM)", {{{D::knee_ext, 80.0}}}, 1, {}},
    {"vl", "vastus lateralis", {{{D::knee_ext, 40.0}}}, 1, {}},
    {"am", "adductor magnus", {{{D::hip_ext, 19.0}, {D::hip_abd, -15.0}}}, 2, {}},
    {"gx", "gluteus maximus", {{{D::hip_ext, 28.0}}}, 1, {}},
    // Table I lists SM for hip adduction too; its share of the 30 is small.
    {"sm", "semimembranosus", {{{D::hip_ext, 16.0}, {D::hip_abd, -5.0}, {D::knee_ext, -15.0}}},
     3, {}},
    {"le", "lumbar erector spinae", {{{D::trunk_ext, 35.0}}}, 1, {}},
    {"te", "thoracic erector spinae (surface, assumed)", {{{D::trunk_ext, 20.0}}}, 1, {}},
    {"rf", "rectus femoris (surface, assumed)", {{{D::hip_ext, -20.0}, {D::knee_ext, 15.0}}}, 2,
     {}},
    {"gm", "gluteus medius", {{{D::hip_abd, 44.0}}}, 1, {}},
    {"ab", "adductor brevis (surface, assumed)", {{{D::hip_abd, -10.0}}}, 1, {}},
    {"ip", "iliopsoas (assumed)", {{{D::hip_ext, -30.0}}}, 1, {}},
    // Seed 001 §2.1 lists TF among S2's knee flexors; anatomically it flexes and abducts the hip.
    {"tf", "tensor fasciae latae (assumed)",
     {{{D::hip_ext, -10.0}, {D::hip_abd, 10.0}, {D::knee_ext, -5.0}}}, 3, {}},
    {"sa", "sartorius (assumed)", {{{D::hip_ext, -10.0}, {D::knee_ext, -5.0}}}, 2, {}},
    // Lateral trunk bend has no degree of freedom in the two-plane model (pelvis and trunk are
    // one body), so QL's moment is internal there; it is kept so its activation is reported.
    {"ql", "quadratus lumborum (assumed)", {{{D::trunk_lateral, 20.0}}}, 1, {}},
}};
}  // namespace muscle_strength_detail

inline const std::array<MuscleGroup, 16>& muscle_groups() {
  return muscle_strength_detail::kGroups;
}

// The group of `abbrev`, or nullptr when it is not one of seed 001 Table 2's abbreviations.
inline const MuscleGroup* find_muscle_group(std::string_view abbrev) {
  const auto& groups = muscle_groups();
  const auto it = std::find_if(groups.begin(), groups.end(),
                               [&](const MuscleGroup& g) { return g.abbrev == abbrev; });
  return it == groups.end() ? nullptr : &*it;
}

}  // namespace stance
