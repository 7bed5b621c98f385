#pragma once
// Everything the supervisor needs from the subject profile, flattened to plain numbers so
// update() never searches names or reads TOML. Built once at load by make_supervisor_config.
#include <cstddef>
#include <string>
#include <vector>

#include "config/profile.hpp"
#include "core/geometry.hpp"
#include "core/pull.hpp"
#include "core/time.hpp"

namespace stance::states {

// Detector and recovery defaults. The profile format has no keys for them yet; each is
// chosen from seed 001's protocol so that a normal quiet stance never trips it.
struct SupervisorDefaults {
  // CoP error that counts as a disturbance: well outside the target circle the subject holds
  // with the display (seed 001 §2.6.1; default tolerance 10 mm), so sway never trips it. The
  // config raises it to twice the largest posture tolerance if that is larger.
  static constexpr double disturbance_cop_error_mm = 25.0;
  // Walker load change that counts as a disturbance, in % body weight: the smallest
  // calibrated pull of seed 001 §2.6.2 (S1 backward, 2 % BW); the arms take a share of it.
  static constexpr double disturbance_walker_pct_bw = 2.0;
  // Both detectors must stay over threshold this long: 5 ticks at 100 Hz, 2 samples at seed
  // 001's 40 Hz, so one noisy sample never trips them; half the 100 ms pull rise (§2.6.2).
  static constexpr Nanos disturbance_hold = from_ms(50);
  // Settled: CoP speed below this for settle_time. 20 mm/s crosses the default 10 mm target
  // circle in no less than 0.5 s, slower than the corrections the subject makes on the display.
  static constexpr double settle_speed_mm_s = 20.0;
  // Seed 001 §2.8 takes 0.30 s of quiet standing as the pre-perturbation baseline.
  static constexpr Nanos settle_time = from_ms(300);
  // Seed 001 §2.6.2 spaced pulls 5 s apart so the subject could resume a quiet stance, and
  // §3.2's cycles settled 1.2-1.5 s after the pull: not settled in 5 s is not normal.
  static constexpr Nanos recovery_timeout = from_seconds(5.0);
  // Largest pull accepted: seed 001 used at most 6 % BW, chosen to keep the CoP inside the
  // base of support (§4); 10 % leaves room for protocols without approaching a fall.
  static constexpr double max_pull_pct_bw = 10.0;
  // A warning is cleared once its cause has been gone this long. A cause that comes and goes
  // from tick to tick (at 1 kHz the unfiltered eq 6 derivative makes the interlock clamp
  // every other tick) is then one warning, not thousands of warning / cleared pairs that
  // would bury every other event in the log and on the monitors.
  static constexpr Nanos warning_clear_hold = from_ms(500);
};

struct SupervisorConfig {
  std::vector<std::string> posture_names;  // profile order
  std::size_t erect_index = 0;
  // Per posture, per muscle (profile order), µs: erect uses p_norm_us; leaning postures use
  // lean_p_norm_us where given, else p_norm_us (seed 001 Table 2 and its brackets).
  std::vector<std::vector<double>> posture_baseline_us;
  std::vector<Vec2> posture_target_mm;
  std::vector<double> posture_tolerance_mm;

  Nanos sit_to_stand = from_seconds(3.0);  // design.md default ramp durations
  Nanos stand_to_sit = from_seconds(3.0);
  Nanos posture_change = from_seconds(2.0);
  config::ControllerMode initial_controller = config::ControllerMode::cop;  // [control] mode

  double weight_n = 0.0;  // pull force = pct / 100 * weight
  config::Pulls pulls;    // protocol magnitudes per direction, % BW (seed 001 §2.6.2)
  double max_pull_pct_bw = SupervisorDefaults::max_pull_pct_bw;

  double disturbance_cop_error_mm = SupervisorDefaults::disturbance_cop_error_mm;
  double disturbance_walker_change_n = 0.0;
  Nanos disturbance_hold = SupervisorDefaults::disturbance_hold;
  double settle_speed_mm_s = SupervisorDefaults::settle_speed_mm_s;
  Nanos settle_time = SupervisorDefaults::settle_time;
  Nanos recovery_timeout = SupervisorDefaults::recovery_timeout;
  Nanos warning_clear_hold = SupervisorDefaults::warning_clear_hold;

  std::size_t muscle_count() const;
  // Index of the posture named `name`, or posture_names.size() when unknown.
  std::size_t find_posture(std::string_view name) const;
  std::string known_postures() const;  // "erect, forward, ..." for refusal texts
  double pull_pct_bw(PullDirection d) const;  // the protocol magnitude of `pulls`
};

// Throws std::invalid_argument naming the field when the profile cannot drive a supervisor
// (no erect posture, no muscles, non-positive mass or ramp time). Uses only the header
// of config/: it does not need the loader.
SupervisorConfig make_supervisor_config(const config::Profile& profile);

}  // namespace stance::states
