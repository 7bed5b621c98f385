#pragma once
// How the profile's muscles make joint moments, as the controller knows it, and the per-tick
// inverse from desired joint moments to pulse widths (issue 14: "turns the desired joint
// moments into PWs by a per-tick inverse within each muscle's band, no optimiser in the tick").
//
// Every profile muscle takes part, postural or controlled (in `joint` mode none is held constant,
// seed 000). Strength table: muscle m's moment per unit excitation on DOF d, s(m, d) (N m), from
// its group's peak moments (core/muscle_strength.hpp, seed 000 Table I; the same numbers the
// simulated subject uses) x its electrode's share x its profile strength_scale / the number of
// electrodes on that group and side. The controller does not know the simulated moment-angle
// and moment-velocity curves: at upright they give 0.4-0.8 of these peaks, a model error the
// feedback absorbs.
//
// The inverse, one fixed pass (deterministic, allocation-free):
// 1. Every muscle starts at its band floor's excitation e_lo = r(floor), r the recruitment
//    curve (threshold_us -> 0, saturation_us -> 1); its ceiling is e_hi = r(p_max_us).
// 2. Each muscle is driven for one DOF, its primary: the group's largest |moment| (the first
//    listed on a tie). QL (lateral bend, not a feedback DOF) is never driven.
// 3. The active DOFs are visited in kAllocationOrder: trunk, ankles, hip F/E, knees, hip Ab/Ad.
//    For DOF d: need = desired_d - (moment on d of every muscle not driven for d, at its current
//    excitation: set earlier in the pass, or still at its floor). The muscles driven for d
//    whose moment has need's sign are the agonists, the others the antagonists; antagonists
//    stay at their floor (their floor moment is part of need), agonists share what is left in
//    proportion to their strength: one excitation u = need' / sum s(agonist, d), each agonist
//    at clamp(u, e_lo, e_hi). A negative need recruits the antagonists of the positive sense.
//    The order makes the compensation of side effects exact: every group's secondary DOFs
//    (GS's knee flexion, SM's and AM's adduction, RF's knee extension, ...) come after its
//    primary one, which a test checks on the whole table.
// 4. PW = floor for e <= 0, else threshold + e (saturation - threshold), clamped to the band
//    [floor, p_max_us]. Full excitation is saturation_us (seed 001 §2.4: force stops rising
//    there; S1's and S2's profiles set it to p_max_us), so a demand beyond capacity sends
//    min(saturation_us, p_max_us). Inactive DOFs' muscles stay at the floor.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "config/profile.hpp"
#include "control/body_model.hpp"
#include "core/muscle_strength.hpp"

namespace stance::control {

inline constexpr std::array<Joint, kJointCount> kAllocationOrder{
    Joint::trunk_pitch, Joint::r_ankle_pf, Joint::l_ankle_pf, Joint::r_hip_fe, Joint::l_hip_fe,
    Joint::r_knee_fe,   Joint::l_knee_fe,  Joint::r_hip_ab,   Joint::l_hip_ab};

// The feedback DOF a group's action moves on `right` or left side; nullopt for lateral bend.
std::optional<Joint> joint_of(MuscleDof dof, bool right);

struct MuscleStrength {
  std::string name;
  JointVector moment_per_excitation_nm{};  // s(m, d), signed; 0 on DOFs it does not cross
  std::optional<Joint> primary;            // the DOF it is driven for
  double threshold_us = 0.0, saturation_us = 0.0;
  double floor_us = 0.0, p_max_us = 0.0;                // the band
  double floor_excitation = 0.0, max_excitation = 0.0;  // e_lo, e_hi
};

struct Allocation {
  std::vector<double> excitation;  // per muscle, profile order
  std::vector<double> pw_us;       // per muscle, in [floor, p_max_us]
  JointVector achieved_nm{};       // sum over muscles of excitation x s(m, d): the model's view
};

class MuscleAllocation {
 public:
  // `floor_us` per muscle in profile order (the joint_min_us); empty = each muscle's
  // p_norm_us. Throws std::invalid_argument naming the muscle for a name that is not
  // <r|l>_<abbrev>[_n] with one of seed 001's abbreviations, saturation_us <= threshold_us,
  // threshold_us < 0, a floor outside [0, p_max_us], or a floor list of the wrong size.
  explicit MuscleAllocation(const std::vector<config::Muscle>& muscles,
                            const std::vector<double>& floor_us = {});

  // The inverse above; the reference stays valid until the next call. Allocation-free.
  // Non-finite desired moments on an active DOF leave its muscles at the floor.
  const Allocation& allocate(const JointVector& desired_nm, const JointMask& active);

  // The excitation's PW on muscle i's curve, in its band (step 4).
  double pw_of(std::size_t i, double excitation) const;
  // Sum over muscles whose primary is d of e_hi x s(m, d) with the sign `positive`: what the
  // DOF can make at most in that sense with the others at rest.
  double capacity_nm(Joint d, bool positive) const;

  const std::vector<MuscleStrength>& muscles() const { return muscles_; }

 private:
  std::vector<MuscleStrength> muscles_;
  Allocation out_;
};

}  // namespace stance::control
