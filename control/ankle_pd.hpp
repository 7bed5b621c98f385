#pragma once
// Seed 002 (002_3be28fffbd852206.txt) §II.B / §III.A: the single-DOF ankle PD that regulates
// quiet standing as an inverted pendulum (m = 76 kg, I = 66 kg m^2, h = 0.87 m) despite a
// 135 ms total loop delay:
//   T = KP e + KD de/dt,  e = theta_ref - theta,  KP = 750 N m/rad, KD = 350 N m s/rad,
// theta the ankle's plantarflexion (core/sensors.hpp's sense: a forward sway is dorsiflexion,
// e > 0, and the torque plantarflexes). The reference is a held set-point, so de/dt = -theta_dot
// (derivative on the measurement: a set-point change makes no derivative kick).
// §III.A's kernel filtered the measurement with a 3rd-order 10 Hz Butterworth
// (control/butterworth.hpp) and limited the torque (26 N m per leg); both are options here.
// With the filter on, the angle and the rate go through identical filters: a linear
// time-invariant filter commutes with differentiation, so this is the derivative of the
// filtered angle with no extra differencing noise. The filters start from the first sample
// (no transient from zero). Pure: no clock, no I/O; one call per tick.
#include <limits>
#include <optional>

#include "control/butterworth.hpp"

namespace stance::control {

struct AnklePdSettings {
  double kp_nm_per_rad = 750.0;    // seed 002 §II.B
  double kd_nm_s_per_rad = 350.0;  // seed 002 §II.B
  bool butterworth = false;        // seed 002 §III.A's 3rd-order 10 Hz low-pass
  double rate_hz = 100.0;          // control rate, for the filter
  // |T| limit; seed 002 §III.A used 26 N m per leg (52 N m for both ankles).
  double max_torque_nm = std::numeric_limits<double>::infinity();
};

class AnklePd {
 public:
  // Throws std::invalid_argument naming the setting: gains not finite and >= 0, a torque limit
  // not > 0, or (filter on) a rate the 10 Hz filter cannot run at (Butterworth3LowPass).
  explicit AnklePd(const AnklePdSettings& settings);

  // One tick: the ankle torque (N m, plantarflexion positive). A non-finite input gives 0 and
  // leaves the filters untouched.
  double step(double reference_rad, double angle_rad, double rate_rad_s);

  void reset();  // filters restart from the next sample
  // The angle and rate the PD last used (filtered when the filter is on).
  double feedback_angle_rad() const { return angle_; }
  double feedback_rate_rad_s() const { return rate_; }
  const AnklePdSettings& settings() const { return settings_; }

 private:
  AnklePdSettings settings_;
  std::optional<Butterworth3LowPass> angle_filter_, rate_filter_;
  bool started_ = false;
  double angle_ = 0.0, rate_ = 0.0;
};

}  // namespace stance::control
