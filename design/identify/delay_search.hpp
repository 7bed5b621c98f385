#pragma once
// The outer search over the UE delay around the least squares (least_squares_fit.hpp). The
// delay is quantised to the physics step in the simulation, so the cost is piecewise
// constant in it: it is searched on whole steps, on the profile of the cost (the others
// refitted by a few least-squares iterations at each delay tried, with forward differences to
// halve their cost, warm-started from the nearest delay done):
// 1. from the subject's delay outward on a coarse grid (coarse_delay_step_s) in each
//    direction while the profile falls;
// 2. two parabolic steps: the vertex through the best coarse point and its neighbours, then
//    through the best and its neighbours at a fifth of the coarse step;
// 3. the full least squares at that delay.
#include "design/identify/least_squares_fit.hpp"

namespace stance::design::identify {

// Fits `choice` to the recording behind `model`. Leaves the model at the fitted delay.
FitOutcome fit(ResidualModel& model, const ParameterChoice& choice, const FitOptions& options);

}  // namespace stance::design::identify
