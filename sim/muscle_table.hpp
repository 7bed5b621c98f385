#pragma once
// Which joint moments each stimulated muscle group makes, and how strongly, in the simulated
// subject. One group per seed 001 Table 2 abbreviation; a profile muscle "<side>_<abbrev>[_n]"
// maps to its group on that side. Moments are for paralysed muscle under supramaximal
// stimulation, far below able-bodied maxima (see core/muscle_strength.hpp for every number's
// source).
#include <algorithm>
#include <array>
#include <cstdint>
#include <string_view>

#include "config/profile.hpp"
#include "core/muscle_strength.hpp"

namespace stance::sim {

enum class Side : std::uint8_t { right = 0, left = 1 };

// The groups, their actions and peak moments live in core/muscle_strength.hpp, shared with
// control/'s body model; the simulated subject uses them under their old names.
using stance::kMuscleDofCount;
using stance::MuscleAction;
using stance::MuscleDof;
using stance::MuscleGroup;

// Throws std::invalid_argument naming the abbreviation when it is not one of seed 001's.
const MuscleGroup& muscle_group(std::string_view abbrev);

// Share of the group's moments one electrode recruits: a nerve cuff recruits everything the
// nerve supplies, an intramuscular electrode one muscle of the group (core/muscle_strength.hpp).
double electrode_fraction(std::string_view abbrev, config::Electrode electrode);

// Isometric moment-angle factor in [0, 1]. `lengthening_rad` is the joint angle measured in
// the direction that stretches the muscle (e.g. hip flexion for a hip extensor), from the
// upright reference posture.
double moment_angle_factor(MuscleDof dof, bool positive_moment, double lengthening_rad);

// The linear curve behind moment_angle_factor, looked up once per muscle action so that the
// physics step does not (moment_angle_factor(dof, positive, x) == angle_curve(dof,
// positive).factor(x), bit for bit).
struct AngleCurve {
  double at_reference = 1.0;  // factor at the upright reference posture
  double slope = 0.0;         // per rad of lengthening
  double factor(double lengthening_rad) const {
    return std::clamp(at_reference + slope * lengthening_rad, 0.0, 1.0);
  }
};
AngleCurve angle_curve(MuscleDof dof, bool positive_moment);

// Moment-velocity factor (Hill 1938 hyperbola while shortening, saturating at 1.5 while
// lengthening). `shortening_rad_s` > 0 when the joint moves the way the muscle pulls it.
// Inline: the physics step evaluates it for every muscle action.
inline double moment_velocity_factor(double shortening_rad_s) {
  // Maximum shortening velocity as a joint angular velocity: ~10 optimal fibre lengths per
  // second (Zajac 1989, seed 000 ref [27]) over fibre-length to moment-arm ratios of ~1-2
  // gives 10-20 rad/s; we take the slow end for atrophied, stimulated muscle.
  constexpr double kMaxShorteningRadS = 12.0;
  constexpr double kHillCurvature = 0.25;  // Hill's a / F0
  constexpr double kEccentricMax = 1.5;
  const double v = shortening_rad_s / kMaxShorteningRadS;
  if (v >= 0.0) {
    return v >= 1.0 ? 0.0 : (1.0 - v) / (1.0 + v / kHillCurvature);
  }
  // Lengthening: rises from 1 with twice the shortening slope and saturates at 1.5
  // (the eccentric plateau of Katz 1939, as used by Zajac 1989).
  const double s = -v;
  const double rise = 2.0 * (1.0 + 1.0 / kHillCurvature) * s;
  return 1.0 + (kEccentricMax - 1.0) * rise / (rise + (kEccentricMax - 1.0));
}

}  // namespace stance::sim
