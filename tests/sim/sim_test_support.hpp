#pragma once
// Shared helpers for the simulated-subject tests: the seed 001 subjects as the config room
// loads them, constant stimulation patterns, standing the subject up, and the CoP computed
// from the plates the way a controller would (seed 001 eq 1-2, design frame), independently
// of the simulator's own bookkeeping.
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "config/load.hpp"
#include "core/sensors.hpp"
#include "safety/safe_stim_command.hpp"
#include "sim/subject.hpp"
#include "sim/world.hpp"

namespace stance::sim::test {

inline config::Profile subject(const std::string& name) {
  return config::load_profile_by_name(std::string(STANCE_SOURCE_DIR) + "/config/subjects/" +
                                      name + ".toml");
}

// One ChannelCommand per profile muscle, PW chosen per muscle.
inline std::vector<safety::ChannelCommand> commands(
    const config::Profile& p, const std::function<int(const config::Muscle&)>& pw) {
  std::vector<safety::ChannelCommand> out;
  for (const config::Muscle& m : p.muscles) out.push_back({m.channel, pw(m), m.amplitude_ma});
  return out;
}

// The erect baseline (seed 001 Table 2 p_norm) on every muscle.
inline std::vector<safety::ChannelCommand> baseline(const config::Profile& p) {
  return commands(p, [](const config::Muscle& m) { return m.p_norm_us; });
}

inline std::vector<safety::ChannelCommand> no_stimulation(const config::Profile& p) {
  return commands(p, [](const config::Muscle&) { return 0; });
}

inline SimOptions quiet_options(std::uint64_t seed = 1) {
  SimOptions o;
  o.seed = seed;
  o.sensor_noise_scale = 0.0;
  o.postural_noise_scale = 0.0;
  return o;
}

// Holds `stim` from t = 0 (re-sent every 10 ms, like a 100 Hz control loop), rises over 3 s
// and advances to `until`.
inline void stand(Subject& w, const std::vector<safety::ChannelCommand>& stim, Nanos until) {
  w.apply_stimulation(stim);
  w.begin_rise(w.now(), from_seconds(3.0));
  while (w.now() < until) {
    w.advance_to(w.now() + from_ms(10));
    w.apply_stimulation(stim);
  }
}

// Seed 001 eq 1 per foot in the design frame (CoP_x = -M_y/F_z, CoP_y = +M_x/F_z about the
// plate centre, plus the plate's position), eq 2 across the feet.
inline Vec2 cop_from_plates(const ForcePlateSample& s, const config::ForcePlatePlacement& p) {
  const Wrench& l = s.left.wrench;
  const Wrench& r = s.right.wrench;
  const Vec2 cl{p.left_center_m.x - l.my / l.fz, p.left_center_m.y + l.mx / l.fz};
  const Vec2 cr{p.right_center_m.x - r.my / r.fz, p.right_center_m.y + r.mx / r.fz};
  const double fz = l.fz + r.fz;
  return {(cl.x * l.fz + cr.x * r.fz) / fz, (cl.y * l.fz + cr.y * r.fz) / fz};
}

inline double magnitude(Vec3 v) { return std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z); }
inline double horizontal(Vec3 v) { return std::hypot(v.x, v.y); }

inline PullProfile pull(PullDirection d, double pct_bw, const config::Profile& p) {
  PullProfile out;
  out.direction = d;
  out.peak_n = pct_bw / 100.0 * p.subject.weight_n();
  return out;
}

}  // namespace stance::sim::test
