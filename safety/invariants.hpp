#pragma once
// An independent re-check of every SafeStimCommand against design.md's interlock invariants,
// after the interlock made it and before it is written. Its bounds are derived from the
// profile here, not taken from the Interlock, so a wrong ceiling in one is caught by the
// other. A broken invariant raises invariant_violated (stim_off) and the loop writes
// Interlock::off instead. The randomised tests use it as their oracle.
//
// Invariants, per channel, for the tick described by the same InterlockContext the
// interlock got:
//   channel_map   - one command per profile muscle, in order, with its channel number;
//   pw_range      - 0 <= PW <= min(p_max, hardware max);
//   amplitude     - exactly the muscle's configured amplitude, within its electrode limit;
//   charge        - amplitude x PW within the electrode type's charge limit (and Shannon's
//                   k = 1.85 where the profile gives the electrode's area);
//   stim_off / zero_in_sit - PW 0;
//   closed_loop_floor - in closed loop at or above the floor of the controller running
//                   (interlock.hpp: cop = the baseline on controlled muscles, joint = every
//                   muscle's joint_min_us, blend = the lower of both on controlled ones), or
//                   rising toward it at exactly the slew limit;
//   slew          - |PW - previous written PW| <= slew limit x elapsed, except changes to 0
//                   demanded by stim_off or zero_in_sit.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "config/profile.hpp"
#include "safety/interlock.hpp"
#include "safety/safe_stim_command.hpp"

namespace stance::safety {

enum class Invariant : std::uint8_t {
  channel_map,
  pw_range,
  amplitude,
  charge,
  stim_off,
  zero_in_sit,
  closed_loop_floor,
  slew,
};
std::string_view to_string(Invariant i);

struct InvariantViolation {
  std::size_t muscle = 0;  // profile order
  Invariant invariant = Invariant::pw_range;
  std::string detail;
};

class InvariantChecker {
 public:
  explicit InvariantChecker(const config::Profile& profile);

  // Violations of `command` (empty: all hold). Does not change the slew reference.
  const std::vector<InvariantViolation>& check(const SafeStimCommand& command,
                                               const InterlockContext& ctx);
  // `command` reached the stimulator: it is the reference for the next slew check.
  void note_written(const SafeStimCommand& command);

 private:
  struct Limits {
    int channel;
    int pw_max_us;
    double amplitude_ma;
    double amplitude_max_ma;
    double charge_max_uc;
    std::optional<double> area_mm2;
    bool controlled;
    std::string name;
    int joint_floor_us;  // the joint mode's closed-loop floor (joint_min_us, default p_norm)
  };
  void violate(std::size_t i, Invariant inv, std::string detail);

  std::vector<Limits> limits_;
  double slew_us_per_s_;
  std::vector<int> previous_pw_;
  Nanos previous_stamp_ = 0;
  bool have_previous_ = false;
  std::vector<InvariantViolation> violations_;
};

}  // namespace stance::safety
