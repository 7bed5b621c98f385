#include "safety/profile_hash.hpp"

#include <bit>
#include <cstring>
#include <string>

namespace stance::safety {

namespace {

// FNV-1a's step applied to 64-bit words rather than bytes: the loop hashes the profile every
// tick (ControlLoop's check context), and byte-at-a-time it was ~3 us of a ~6.5 us tick.
// Each step (h ^ w) * odd is a bijection of h for a fixed word, so a profile that differs from
// the one at start in any single word always gives a different digest.
class WordHash {
 public:
  void u64(std::uint64_t v) {
    h_ ^= v;
    h_ *= 0x100000001b3ULL;
  }
  // Bytes in 8-byte words, the last one zero-padded (the length is hashed by text()).
  void bytes(const void* data, std::size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (; n >= 8; n -= 8, p += 8) {
      std::uint64_t w;
      std::memcpy(&w, p, 8);
      u64(w);
    }
    if (n > 0) {
      std::uint64_t w = 0;
      std::memcpy(&w, p, n);
      u64(w);
    }
  }
  // Bit pattern, so -0.0 and 0.0 differ and nothing is lost to rounding.
  void real(double v) { u64(std::bit_cast<std::uint64_t>(v)); }
  void integer(long long v) { u64(static_cast<std::uint64_t>(v)); }
  // Length first, so ("ab","c") and ("a","bc") differ.
  void text(const std::string& s) {
    u64(s.size());
    bytes(s.data(), s.size());
  }
  template <class T, class F>
  void optional(const std::optional<T>& o, F&& f) {
    u64(o.has_value());
    if (o) f(*o);
  }
  void vec(Vec2 v) {
    real(v.x);
    real(v.y);
  }
  std::uint64_t value() const { return h_; }

 private:
  std::uint64_t h_ = 0xcbf29ce484222325ULL;
};

}  // namespace

std::uint64_t profile_hash(const config::Profile& p) {
  WordHash h;
  h.text(p.subject.name);
  h.real(p.subject.mass_kg);
  h.real(p.subject.height_m);
  h.optional(p.subject.age_years, [&](int v) { h.integer(v); });
  h.optional(p.subject.injury_level, [&](const std::string& v) { h.text(v); });
  h.optional(p.subject.ais, [&](const std::string& v) { h.text(v); });

  h.real(p.control.rate_hz);
  h.real(p.control.sit_to_stand_s);
  h.real(p.control.stand_to_sit_s);
  h.real(p.control.posture_change_s);
  h.integer(static_cast<int>(p.control.cop_filter));
  h.integer(static_cast<int>(p.control.mode));
  h.real(p.control.blend_s);
  for (const config::PidGains* g : {&p.gains_ap, &p.gains_ml}) {
    h.real(g->kp);
    h.real(g->kd);
    h.real(g->ki);
    h.real(g->n);
  }
  h.real(p.pulls.fo_pct_bw);
  h.real(p.pulls.ba_pct_bw);
  h.real(p.pulls.ri_pct_bw);
  h.real(p.pulls.le_pct_bw);

  h.u64(p.base_of_support_mm.size());
  for (Vec2 v : p.base_of_support_mm) h.vec(v);
  h.u64(p.postures.size());
  for (const config::Posture& x : p.postures) {
    h.text(x.name);
    h.real(x.target_x_mm);
    h.real(x.target_y_mm);
    h.real(x.tolerance_mm);
  }
  h.u64(p.muscles.size());
  for (const config::Muscle& m : p.muscles) {
    h.text(m.name);
    h.integer(m.channel);
    h.integer(static_cast<int>(m.function));
    h.optional(m.plane, [&](config::Plane v) { h.integer(static_cast<int>(v)); });
    h.integer(m.direction);
    h.integer(m.p_norm_us);
    h.integer(m.p_max_us);
    h.optional(m.lean_p_norm_us, [&](int v) { h.integer(v); });
    h.real(m.amplitude_ma);
    h.integer(static_cast<int>(m.electrode));
    h.optional(m.electrode_area_mm2, [&](double v) { h.real(v); });
    h.integer(m.threshold_us);
    h.integer(m.saturation_us);
    h.optional(m.joint_min_us, [&](int v) { h.integer(v); });
  }
  h.vec(p.plates.left_center_m);
  h.vec(p.plates.right_center_m);

  h.integer(p.limits.hardware_pw_max_us);
  h.real(p.limits.pulse_frequency_hz);
  h.real(p.limits.slew_limit_us_per_s);
  h.real(p.limits.standing_time_limit_s);
  for (const config::ElectrodeLimits& e : p.limits.electrode) {
    h.real(e.amplitude_max_ma);
    h.real(e.charge_max_uc);
  }
  return h.value();
}

}  // namespace stance::safety
