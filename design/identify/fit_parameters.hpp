#pragma once
// The subject parameters identify fits (issue 12 §1): `ue` = the upper-extremity model's
// delay, gains and intrinsic impedance (sim/upper_extremity.hpp), plus its force cap only
// when the recording reaches it; `strength` = one strength_scale per muscle group (both
// sides' GS share one, GM another, ...) for the controlled muscles' groups the recording
// excites, i.e. whose applied PW varies over the fitted rows; `strength.<group>` names one
// group instead (any group whose PW varies). A group held at one PW only shifts the static
// posture, which the arms and the other groups absorb: it keeps its value and the report
// says why.
#include <string>
#include <vector>

#include "config/model_bounds.hpp"
#include "config/profile.hpp"
#include "design/identify/recorded_session.hpp"

namespace stance::design::identify {

struct FitSelection {
  bool ue = false;
  bool strength = false;                    // every excited controlled group
  std::vector<std::string> strength_groups;  // strength.<group>: these only
};
// Comma-separated "ue", "strength", "strength.<group>". Throws IdentifyError naming an
// unknown entry.
FitSelection parse_fit_selection(const std::string& text);

struct Bound {
  double lower = 0.0;
  double upper = 0.0;
};

enum class ParameterKind { kp, ki, kd, intrinsic_k, intrinsic_b, force_cap_bw, strength };

struct FitParameter {
  std::string name;     // as written in the profile: "upper_extremity.kp_n_per_m", "strength_scale.gs"
  ParameterKind kind = ParameterKind::kp;
  std::string group;    // strength: the muscle abbreviation ("gs")
  double initial = 0.0;  // the subject's value: where the fit starts, and the scale
  Bound bound;
};

// The muscle group of a profile muscle name: "r_gs" -> "gs", "l_gx_2" -> "gx".
std::string muscle_group_of(const std::string& muscle_name);

struct ParameterChoice {
  std::vector<FitParameter> parameters;  // continuous ones (the UE delay is searched apart)
  bool fit_delay = false;
  Bound delay_bound;
  std::vector<std::string> notes;  // what is not fitted and why
};
ParameterChoice choose_parameters(const FitSelection& selection, const config::Profile& subject,
                                  const RecordedSession& session,
                                  const config::ModelBounds& bounds);

// Writes `value` of `p` into `profile` (every muscle of a strength group).
void apply_parameter(const FitParameter& p, double value, config::Profile& profile);

}  // namespace stance::design::identify
