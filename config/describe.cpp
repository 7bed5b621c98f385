// `stance check-config`: what was loaded, in the words and units of the profile format, so an
// operator can compare it with the clinic sheet before anyone stands up.
#include <fmt/format.h>

#include "config/load.hpp"
#include "config/model_bounds.hpp"
#include "core/units.hpp"

namespace stance::config {

namespace {
std::string gains_line(const char* plane, const PidGains& g) {
  return fmt::format("  {}: kp {:g}  kd {:g}  ki {:g}  N {:g}   (per mm of CoP, seed 001 Table 3)\n",
                     plane, g.kp, g.kd, g.ki, g.n);
}

std::string subject_line(const Subject& s) {
  std::string out = fmt::format("Subject {}: {:g} kg ({:.0f} N), {:g} m", s.name, s.mass_kg,
                                s.weight_n(), s.height_m);
  if (s.age_years) out += fmt::format(", age {}", *s.age_years);
  if (s.injury_level) out += fmt::format(", injury {}", *s.injury_level);
  if (s.ais) out += fmt::format(", AIS {}", *s.ais);
  return out + "\n";
}

std::string limits_section(const SiteLimits& l) {
  std::string out = fmt::format(
      "Limits from {}: hardware PW max {} us, {:g} Hz, slew {:g} us/s, standing time {:g} s\n",
      l.source_file, l.hardware_pw_max_us, l.pulse_frequency_hz, l.slew_limit_us_per_s,
      l.standing_time_limit_s);
  for (int e = 0; e < kElectrodeTypeCount; ++e) {
    const auto type = static_cast<Electrode>(e);
    out += fmt::format("  {:<13} amplitude <= {:g} mA, charge <= {:g} uC per phase\n",
                       to_string(type), l.of(type).amplitude_max_ma, l.of(type).charge_max_uc);
  }
  return out;
}
// The simulated subject's model parameters: what a fitted or tuned profile changed.
std::string model_section(const Profile& p) {
  const UpperExtremityModel defaults;
  std::string out = fmt::format("Upper extremity model (simulated subject; {}):\n",
                                p.upper_extremity == defaults ? "defaults" : "from [upper_extremity]");
  for (const UpperExtremityKey& k : upper_extremity_keys()) {
    const double v = p.upper_extremity.*k.value;
    if (v == defaults.*k.value) out += fmt::format("  {:<28} {:>8g} {}\n", k.name, v, k.unit);
    else out += fmt::format("  {:<28} {:>8g} {:<14} (default {:g})\n", k.name, v, k.unit, defaults.*k.value);
  }
  std::string scaled;
  for (const Muscle& m : p.muscles) {
    if (m.strength_scale != 1.0) scaled += fmt::format(" {} {:g}", m.name, m.strength_scale);
  }
  out += scaled.empty() ? "Strength scales: all 1 (seed 000 Table I strengths)\n"
                        : "Strength scales (x seed 000 Table I, others 1):" + scaled + "\n";
  const JointSensorModel& js = p.joint_sensors;
  out += fmt::format("Joint sensors (simulated; {}): noise {:g} rad, {:g} rad/s; delay {:g} s\n",
                     js == JointSensorModel{} ? "defaults" : "from [joint_sensors]", js.noise_rad,
                     js.noise_rad_s, js.delay_s);
  if (p.provenance) {
    out += fmt::format("Provenance ({} entries; a record, nothing runs from it):\n",
                       p.provenance->entries.size());
    for (const auto& [key, value] : p.provenance->entries) out += fmt::format("  {} = {}\n", key, value);
  }
  return out;
}
}  // namespace

std::string describe(const Profile& p) {
  std::string out = fmt::format("Profile {}\n", p.source_file);
  out += subject_line(p.subject);
  const ControlSettings& c = p.control;
  out += fmt::format(
      "Control: {:g} Hz ({:g} ms period), ramps sit-to-stand {:g} s, stand-to-sit {:g} s, "
      "posture change {:g} s, CoP filter {}\n",
      c.rate_hz, 1000.0 / c.rate_hz, c.sit_to_stand_s, c.stand_to_sit_s, c.posture_change_s,
      to_string(c.cop_filter));
  out += "Gains:\n" + gains_line("AP", p.gains_ap) + gains_line("ML", p.gains_ml);
  const double bw = p.subject.weight_n() / 100.0;  // N per % body weight
  const Pulls& u = p.pulls;
  out += fmt::format(
      "Pulls (% BW): FO {:g} ({:.1f} N), BA {:g} ({:.1f} N), RI {:g} ({:.1f} N), LE {:g} ({:.1f} N)\n",
      u.fo_pct_bw, u.fo_pct_bw * bw, u.ba_pct_bw, u.ba_pct_bw * bw, u.ri_pct_bw, u.ri_pct_bw * bw,
      u.le_pct_bw, u.le_pct_bw * bw);
  out += "Base of support (mm):";
  for (const Vec2& v : p.base_of_support_mm) out += fmt::format(" ({:g}, {:g})", v.x, v.y);
  out += fmt::format("\nForce plates (mm): left ({:g}, {:g}), right ({:g}, {:g})\n",
                     m_to_mm(p.plates.left_center_m.x), m_to_mm(p.plates.left_center_m.y),
                     m_to_mm(p.plates.right_center_m.x), m_to_mm(p.plates.right_center_m.y));
  out += fmt::format("Postures ({}):\n", p.postures.size());
  for (const Posture& q : p.postures) {
    out += fmt::format("  {:<14} target ({:g}, {:g}) mm, tolerance {:g} mm{}\n", q.name,
                       q.target_x_mm, q.target_y_mm, q.tolerance_mm,
                       q.leaning() ? ", lean baselines" : "");
  }
  out += fmt::format("Muscles ({}):\n", p.muscles.size());
  out += fmt::format("  {:>3} {:<8} {:<10} {:<5} {:>3} {:>6} {:>5} {:>5} {:>7} {:<13} {:>9} {:>9}\n",
                     "ch", "name", "function", "plane", "dir", "p_norm", "p_max", "lean", "amp_mA",
                     "electrode", "charge_uC", "recruit");
  for (const Muscle& m : p.muscles) {
    const bool controlled = m.function == MuscleFunction::controlled;
    out += fmt::format(
        "  {:>3} {:<8} {:<10} {:<5} {:>3} {:>6} {:>5} {:>5} {:>7g} {:<13} {:>9.3f} {:>4}-{:<4}\n",
        m.channel, m.name, to_string(m.function), m.plane ? to_string(*m.plane) : "-",
        controlled ? fmt::format("{:+d}", m.direction) : "-", m.p_norm_us, m.p_max_us,
        m.lean_p_norm_us ? std::to_string(*m.lean_p_norm_us) : "-", m.amplitude_ma,
        to_string(m.electrode), charge_per_phase_uc(m.amplitude_ma, m.p_max_us), m.threshold_us,
        m.saturation_us);
  }
  return out + model_section(p) + limits_section(p.limits);
}

}  // namespace stance::config
