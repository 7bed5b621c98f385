#pragma once
// Stimulated muscles of the simulated subject, one per profile channel: what the stimulator
// delivers (PW, amplitude) -> electromechanical delay -> recruitment -> first-order activation
// with different rise and fall times -> optional fatigue. The joint moments they make are in
// joint_moments.hpp.
#include <array>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <string>
#include <vector>

#include "config/profile.hpp"
#include "core/time.hpp"
#include "sim/muscle_table.hpp"

namespace stance::sim {

struct MuscleParams {
  // First-order activation dynamics. Zajac 1989 (seed 000 ref [27]) gives activation /
  // deactivation time constants of ~10-20 / ~30-60 ms for voluntary drive; paralysed muscle
  // stimulated at 20 Hz (seed 001 §2.1) is in unfused tetanus and slower, so we take 40 ms
  // rise and 80 ms fall.
  double rise_s = 0.040;
  double fall_s = 0.080;
  // Electromechanical delay from a stimulus change to the start of force change: ~10 ms
  // (seed 002 §II, tau_E) to ~50 ms (Cavanagh & Komi 1979, Eur J Appl Physiol 42:159); 25 ms.
  double electromechanical_delay_s = 0.025;
  // Fatigue, off by default: the fitness model of Riener, Quintern & Schmidt 1996 (J Biomech
  // 29:1157), d(fit)/dt = (floor - fit) a / T_fat + (1 - fit)(1 - a) / T_rec. Seed 001 §4: the
  // implanted subjects stand > 30 min before fatiguing, surface-stimulated ones within ~3 min
  // (its refs [14], [25]), hence the two fatigue times.
  bool fatigue = false;
  double fatigue_implanted_s = 1800.0;
  double fatigue_surface_s = 180.0;
  double recovery_s = 300.0;
  double fitness_floor = 0.3;
};

struct MuscleUnit {
  std::string name;
  Side side = Side::right;
  const MuscleGroup* group = nullptr;
  // Of the group's moments: the electrode's fraction (electrode_fraction) over the number of
  // electrodes on this muscle and side (l_gx_1, l_gx_2 share GX).
  double share = 1.0;
  // angle_curve() of each of the group's actions, looked up once (joint_moments.cpp).
  std::array<AngleCurve, 3> angle_curves{};
  int channel = 0;
  double threshold_us = 0.0;
  double saturation_us = 0.0;
  double calibrated_amplitude_ma = 0.0;  // the profile's constant amplitude
  bool surface = false;

  int applied_pw_us = 0;  // what the stimulator last delivered
  double applied_amplitude_ma = 0.0;
  double recruitment = 0.0;  // after the delay, [0, 1]
  double activation = 0.0;   // [0, 1]
  double fitness = 1.0;      // fatigue factor, 1 when fresh

  // Force-producing drive: activation x fitness.
  double drive() const { return activation * fitness; }
};

// PW -> recruitment in [0, 1]: nothing below threshold, linear to full at saturation
// (seed 001 §2.4: p_max is "the maximum PW above which muscle force production did not
// increase"; §2.5 takes activation as p_norm / p_max, i.e. roughly proportional to PW). A
// different amplitude from the calibrated one scales the effective PW by the charge ratio; a
// zero amplitude recruits nothing.
double recruitment_of(const MuscleUnit& m, double pw_us, double amplitude_ma);

class MuscleBank {
 public:
  // Throws std::invalid_argument for a name that is not <r|l>_<abbrev>[_n], duplicate
  // channels, or a recruitment curve with saturation <= threshold.
  MuscleBank(const std::vector<config::Muscle>& muscles, const MuscleParams& params);

  // A stimulator output at time `at` (reaches the muscle after the electromechanical delay).
  // Throws std::invalid_argument for a channel the profile does not have, a negative or
  // non-finite PW or amplitude.
  void command(int channel, int pw_us, double amplitude_ma, Nanos at);

  // Advances to time t (the end of a step of dt seconds).
  void step(Nanos t, double dt_s);

  std::size_t size() const { return units_.size(); }
  const MuscleUnit& operator[](std::size_t i) const { return units_[i]; }
  const std::vector<MuscleUnit>& units() const { return units_; }
  const MuscleParams& params() const { return params_; }
  // Index of the muscle on `channel`, or size() if none.
  std::size_t index_of_channel(int channel) const;

 private:
  struct Pending {
    Nanos effective_at;
    int pw_us;
    double amplitude_ma;
  };
  MuscleParams params_;
  Nanos delay_ = 0;
  // 1 - exp(-dt / rise) and 1 - exp(-dt / fall) for the last step's dt: the physics runs at a
  // fixed step, so they are computed once rather than every step (same values).
  double factors_dt_s_ = -1.0;
  double rise_factor_ = 0.0, fall_factor_ = 0.0;
  std::vector<MuscleUnit> units_;
  // channel -> index into units_ (size() for none) when every channel is in [0, 1024], so
  // that a stimulator write does not search the bank per channel; empty otherwise.
  std::vector<std::size_t> index_by_channel_;
  std::vector<std::deque<Pending>> pending_;
  std::vector<double> delayed_pw_, delayed_amplitude_;
};

}  // namespace stance::sim
