#pragma once
// Runs a set of perturbations (config/perturbation_set.hpp) on the 3-D subject, each from the
// same settled snapshot of the standing model (a copy of its engine data and every other
// state, MujocoSubject::snapshot), not from a new settle: seed 000 §II.G's protocol of a
// pulse and its 500 ms recovery, at the 978-condition scale of seed 000 (its reconstruction,
// config/perturbations/seed000.toml). The stimulation is held as it was when the snapshot
// was taken (open loop); issue 14's joint controllers close this loop.
//
// Deterministic: each perturbation's outcome depends only on the snapshot and the
// perturbation, so the results are the same, bit for bit, for any number of threads.
#include <cstddef>
#include <string>
#include <vector>

#include "config/perturbation_set.hpp"
#include "sim/mujoco/mujoco_subject.hpp"

namespace stance::sim {

struct PerturbationOutcome {
  std::string id;
  bool fell = false;
  std::string fall_reason;
  // Peaks over the perturbation and its recovery, from the snapshot's values.
  double peak_arm_force_change_n = 0.0;  // |walker force - its value at the start|
  double peak_com_shift_mm = 0.0;        // horizontal centre-of-mass excursion
  Vec2 com_shift_at_peak_mm{};           // that excursion's direction (signed)
  double peak_cop_shift_mm = 0.0;        // horizontal whole-body CoP excursion
};

struct PerturbationRunOptions {
  unsigned threads = 1;        // >= 1
  double control_period_s = 0.01;  // how often the held stimulation is re-sent, as a 100 Hz loop
};

// `settled` must be standing. Throws std::invalid_argument otherwise, or for options out of
// range; a perturbation the model refuses (MujocoSubject::start_perturbation) throws too.
std::vector<PerturbationOutcome> run_perturbations(
    const MujocoSubject& settled, const std::vector<config::Perturbation>& perturbations,
    double recovery_s, const std::vector<safety::ChannelCommand>& held_stimulation,
    const PerturbationRunOptions& options = {});

}  // namespace stance::sim
