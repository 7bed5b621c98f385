#pragma once
// The final clamp between every controller and every stimulator (design.md, "Interlock
// invariants"). It is the only producer of SafeStimCommand. Whatever it is asked for, what it
// emits satisfies, per channel:
//   - 0 <= PW <= min(p_max of the muscle, hardware max, charge ceiling); never NaN;
//   - in closed-loop states, a floor that depends on the controller running (issue 14):
//       cop mode:   controlled muscles within [p_norm (the ramping baseline), p_max];
//       joint mode: every muscle within [joint_min_us (default p_norm), p_max], because the
//                   joint controller drives every muscle and may lower them (seed 000);
//       a blend between the two: the lower of the two floors on controlled muscles, nothing
//                   more on postural ones (the blend of two outputs is above the lower floor);
//   - amplitude equals the configured constant (checked against the electrode type's limit at
//     construction);
//   - amplitude x PW <= the electrode type's charge-per-phase limit, and within Shannon's
//     k = 1.85 where the profile gives the electrode's area; checked again at every tick;
//   - |PW change| <= slew limit (µs per second) x elapsed time, except for stim_off;
//   - in `sit` outside the ramps, PW = 0.
// A request it had to change is reported (clamped() and the per-channel reasons), which the
// fault policy turns into a warn: clamping is the interlock doing its job.
// Precedence where two bounds meet: stim_off and zero-in-sit go to 0 at once (the only
// changes exempt from the slew limit); otherwise the slew limit wins over the closed-loop
// floor, so a floor that jumps is approached at the slew limit, never stepped to.
// An independent re-check of every emitted command is safety/invariants.hpp.
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "config/profile.hpp"
#include "core/time.hpp"
#include "safety/safe_stim_command.hpp"

namespace stance::safety {

// Which closed-loop floor applies (see the header comment). The control loop says which
// controller's output it sends; the interlock keeps no controller state of its own.
enum class FloorMode : std::uint8_t { cop, joint, blend };
std::string_view to_string(FloorMode m);

// The closed-loop floor of one muscle, or a negative value for none. `joint_floor_us` is the
// muscle's config::Muscle::joint_floor_us(). Shared by the interlock and the tests' oracle;
// safety/invariants.cpp re-derives it on its own.
double closed_loop_floor_us(FloorMode mode, bool controlled, double baseline_us,
                            double joint_floor_us);

struct InterlockContext {
  Nanos now = 0;
  // Closed loop: controlled muscles are bounded below by the baseline (eq 8's p_norm), or
  // every muscle by its joint_min_us in joint mode (floor_mode).
  bool closed_loop = false;
  FloorMode floor_mode = FloorMode::cop;
  std::span<const double> baseline_us;  // per muscle, profile order; used when closed_loop
  bool zero_required = false;  // `sit` outside its ramp: every PW must be 0
  bool stim_off = false;       // emergency: every PW to 0 now, slew limit exempt
};

enum class ClampRule : std::uint8_t {
  not_finite,
  below_zero,
  above_ceiling,  // p_max, hardware max or charge ceiling
  below_closed_loop_floor,
  slew,
  zero_in_sit,
  stim_off,
  charge,  // the per-tick charge re-check lowered the PW (only if the ceiling were wrong)
};
std::string_view to_string(ClampRule r);

struct ClampNote {
  std::size_t muscle = 0;  // profile order
  ClampRule rule = ClampRule::above_ceiling;
  double requested_us = 0.0;
  int emitted_us = 0;
};

struct ChannelBounds {
  int channel = 0;
  int ceiling_us = 0;  // min(p_max, hardware max, charge ceiling)
  int joint_floor_us = 0;  // the muscle's joint_min_us (default p_norm_us)
  double amplitude_ma = 0.0;
  bool controlled = false;
  double charge_max_uc = 0.0;  // per phase: the electrode type's limit
  std::optional<double> electrode_area_mm2;  // Shannon's limit applies too when given
};
// amplitude x PW within the electrode type's charge limit and, where the area is known,
// Shannon's k = 1.85 (config::within_shannon_limit).
bool charge_within_limits(const ChannelBounds& b, int pw_us);

class Interlock {
 public:
  // Throws std::invalid_argument naming the muscle when the profile cannot be stimulated
  // safely (amplitude not finite, negative or above its electrode type's limit; p_max < 0;
  // no positive hardware maximum or slew limit). The loader rejects these first; this is
  // the backstop for a profile built in code.
  explicit Interlock(const config::Profile& profile);

  // `requested_pw_us` is per muscle in profile order. The result always satisfies every
  // invariant above, whatever the request (NaN, inf, negative, huge).
  SafeStimCommand apply(std::span<const double> requested_pw_us, const InterlockContext& ctx);

  // Every channel to 0 now (the loop writes this instead of a command the independent
  // re-check rejected). Becomes the reference for the next tick's slew limit.
  SafeStimCommand off(Nanos now);

  // The command a watchdog writes when the loop stalls (design.md "hold_baseline"): every
  // channel at `baseline_us` (the current posture's open-loop baseline, as to_setpoint gives
  // it), 0 if ctx says stim_off or zero_required, within the ceilings, and slew-limited from
  // this tick's output assuming it is written no earlier than `write_after` (last tick +
  // period + watchdog margin). Does not change the interlock's own state.
  SafeStimCommand hold_command(std::span<const double> baseline_us, const InterlockContext& ctx,
                               Nanos write_after);
  // The same, refilling `out` (made by an earlier hold_command) without allocating.
  void refill_hold_command(std::span<const double> baseline_us, const InterlockContext& ctx,
                           Nanos write_after, SafeStimCommand& out);

  // A command of this interlock was written by someone else (the watchdog's hold): it is
  // what the stimulator now has, so it is the reference for the next tick's slew limit.
  void note_written(const SafeStimCommand& command);

  // What the last apply() changed, and why (empty when nothing was clamped).
  const std::vector<ClampNote>& last_clamps() const { return clamps_; }
  const std::vector<ChannelBounds>& bounds() const { return bounds_; }
  double slew_limit_us_per_s() const { return slew_us_per_s_; }

 private:
  std::vector<ChannelBounds> bounds_;
  double slew_us_per_s_ = 0.0;
  std::vector<int> last_pw_;
  Nanos last_stamp_ = 0;
  bool have_last_ = false;
  std::uint64_t sequence_ = 0;
  std::vector<ClampNote> clamps_;

  int hold_pw(std::size_t i, std::span<const double> baseline_us, const InterlockContext& ctx,
              Nanos write_after) const;
};

}  // namespace stance::safety
