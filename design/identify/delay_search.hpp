#pragma once
// The outer search over the UE delay around the least squares (least_squares_fit.hpp). The
// delay is quantised to the physics step in the simulation, so the cost is piecewise
// constant in it: it is searched by replays on whole steps. A replay with the other
// parameters held costs one simulation, a refit of them some tens, so the search alternates:
// 1. a few least-squares iterations at the subject's delay, then a coarse scan over the
//    delay's bounds (coarse_delay_step_s) with those values held;
// 2. a few least-squares iterations at the best delay, then a local scan around it
//    (local_delay_step_s, then whole steps), until the best delay stops moving
//    (search_rounds at most): coordinate descent between the delay and the rest;
// 3. the full least squares at that delay.
#include "design/identify/least_squares_fit.hpp"

namespace stance::design::identify {

// Fits `choice` to the recording behind `model`. Leaves the model at the fitted delay.
FitOutcome fit(ResidualModel& model, const ParameterChoice& choice, const FitOptions& options);

}  // namespace stance::design::identify
