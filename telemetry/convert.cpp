#include "telemetry/convert.hpp"

#include <algorithm>
#include <cstring>
#include <stdexcept>

namespace stance::telemetry {

namespace {

// Truncating to the IDL bound, and always NUL-terminated: fixed_string::assign(ptr, n) of
// Fast DDS 2.9 does not terminate, and serialisation reads c_str(). No allocation.
template <std::size_t N>
void assign(eprosima::fastrtps::fixed_string<N>& out, std::string_view s) {
  char buffer[N + 1];
  const std::size_t n = std::min(s.size(), N);
  // An empty view may carry a null pointer, which memcpy must not be given even for 0 bytes.
  if (n > 0) std::memcpy(buffer, s.data(), n);
  buffer[n] = '\0';
  out = static_cast<const char*>(buffer);
}

msg::Vec2Mm vec(Vec2 v) {
  msg::Vec2Mm m;
  m.x(v.x);
  m.y(v.y);
  return m;
}

msg::PostureTarget posture_target(const config::Posture& p) {
  msg::PostureTarget t;
  assign(t.name(), p.name);
  t.target_mm(vec({p.target_x_mm, p.target_y_mm}));
  t.tolerance_mm(p.tolerance_mm);
  return t;
}

void check_count(const char* what, std::size_t n, std::size_t bound) {
  if (n > bound) {
    throw std::invalid_argument("profile has " + std::to_string(n) + " " + what +
                                "; telemetry/idl/Telemetry.idl carries at most " +
                                std::to_string(bound));
  }
}

}  // namespace

void check_profile_fits(const config::Profile& p) {
  check_count("muscles", p.muscles.size(), kMaxChannels);
  check_count("postures", p.postures.size(), kMaxPostures);
  check_count("base-of-support vertices", p.base_of_support_mm.size(), kMaxPolygonVertices);
}

StateSnapshot StateSnapshot::of(const states::Decision& d, Nanos t) {
  StateSnapshot s;
  s.state = d.state;
  s.since = d.since;
  s.ramp = d.ramp;
  s.ramp_kind = d.ramp_kind;
  s.action = d.action;
  s.posture = d.posture;
  s.feedback_on = d.feedback_on;
  s.why = d.why;
  s.t = t;
  return s;
}

bool StateSnapshot::same_as(const states::Decision& d) const {
  return state == d.state && since == d.since && ramp == d.ramp && ramp_kind == d.ramp_kind &&
         action == d.action && posture == d.posture && feedback_on == d.feedback_on &&
         why.code == d.why.code && why.text == d.why.text;
}

void active_flags(const app::TickRecord& rec,
                  std::vector<eprosima::fastrtps::fixed_string<32>>& out) {
  out.clear();
  const auto add = [&out](std::string_view name) {
    if (name.empty() || out.size() >= kMaxActiveFlags) return;
    out.emplace_back();
    assign(out.back(), name);
  };
  // The raised safety flags first (false == healthy: only raised ones are listed).
  std::string_view safety = rec.active_flags;
  while (!safety.empty()) {
    const std::size_t end = safety.find(';');
    add(safety.substr(0, end));
    safety = end == std::string_view::npos ? std::string_view{} : safety.substr(end + 1);
  }
  if (rec.ramp) add("ramp");
  if (rec.feedback_on) add("feedback_on");
  if (rec.closed_loop) add("closed_loop");
  if (!rec.cop_valid) add("cop_invalid");
  if (rec.clamped) add("clamped");
  if (rec.pull_dir) add("pull");
  if (rec.action != safety::FaultAction::none) add(safety::to_string(rec.action));
}

void to_msg(const app::TickRecord& rec, const config::Profile& profile, msg::Telemetry& out) {
  out.t_ns(rec.t);
  out.tick(rec.tick);
  assign(out.state(), states::to_string(rec.state));
  out.ramp(rec.ramp);
  assign(out.action(), safety::to_string(rec.action));
  out.feedback_on(rec.feedback_on);
  out.closed_loop(rec.closed_loop);
  out.cop_valid(rec.cop_valid);
  out.cop_mm(vec(rec.cop_mm));
  out.target_mm(vec(rec.target_mm));
  out.c_ap(rec.c_ap);
  out.c_ml(rec.c_ml);
  out.clamped(rec.clamped);
  out.fz_left_n(rec.fz_left_n);
  out.fz_right_n(rec.fz_right_n);
  out.walker_n().x(rec.walker_n.x);
  out.walker_n().y(rec.walker_n.y);
  out.walker_n().z(rec.walker_n.z);
  out.pull_n(rec.pull_n);
  assign(out.pull_direction(), rec.pull_dir ? to_string(*rec.pull_dir) : std::string_view{});
  const std::size_t n = std::min(rec.applied_pw_us.size(), kMaxChannels);
  out.pw_us().resize(n);
  out.amplitude_ma().resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const int pw = rec.applied_pw_us[i];
    out.pw_us()[i] = static_cast<std::uint16_t>(std::clamp(pw, 0, 65535));
    out.amplitude_ma()[i] =
        i < profile.muscles.size() ? static_cast<float>(profile.muscles[i].amplitude_ma) : 0.0f;
  }
  active_flags(rec, out.active_flags());
}

void to_msg(const StateSnapshot& s, const config::Profile& profile, msg::SupervisorState& out) {
  out.t_ns(s.t);
  assign(out.state(), states::to_string(s.state));
  out.since_ns(s.since);
  out.ramp(s.ramp);
  assign(out.ramp_kind(), states::to_string(s.ramp_kind));
  assign(out.action(), safety::to_string(s.action));
  assign(out.posture(), s.posture < profile.postures.size()
                            ? std::string_view(profile.postures[s.posture].name)
                            : std::string_view{});
  out.feedback_on(s.feedback_on);
  out.reason_code(static_cast<std::uint16_t>(s.why.code));
  assign(out.reason_name(), states::to_string(s.why.code));
  assign(out.reason_text(), s.why.text);
}

void to_msg(const states::Event& e, msg::Event& out) {
  assign(out.kind(), states::to_string(e.kind));
  out.t_ns(e.t);
  assign(out.from_state(), states::to_string(e.from));
  assign(out.to_state(), states::to_string(e.to));
  out.reason_code(static_cast<std::uint16_t>(e.why.code));
  assign(out.reason_name(), states::to_string(e.why.code));
  assign(out.reason_text(), e.why.text);
  assign(out.command_text(), e.command);
}

msg::Profile to_msg(const config::Profile& p, double telemetry_rate_hz) {
  check_profile_fits(p);
  msg::Profile m;
  assign(m.subject(), p.subject.name);
  m.mass_kg(p.subject.mass_kg);
  m.height_m(p.subject.height_m);
  m.control_rate_hz(p.control.rate_hz);
  m.telemetry_rate_hz(telemetry_rate_hz);
  for (const config::Muscle& mu : p.muscles) {
    msg::MuscleInfo i;
    assign(i.name(), mu.name);
    i.channel(static_cast<std::uint16_t>(mu.channel));
    assign(i.function(), config::to_string(mu.function));
    assign(i.plane(), mu.plane ? config::to_string(*mu.plane) : std::string{});
    i.direction(static_cast<std::int16_t>(mu.direction));
    i.p_norm_us(static_cast<std::uint16_t>(mu.p_norm_us));
    i.p_max_us(static_cast<std::uint16_t>(mu.p_max_us));
    i.has_lean_p_norm(mu.lean_p_norm_us.has_value());
    i.lean_p_norm_us(static_cast<std::uint16_t>(mu.lean_p_norm_us.value_or(0)));
    i.amplitude_ma(static_cast<float>(mu.amplitude_ma));
    assign(i.electrode(), config::to_string(mu.electrode));
    m.muscles().push_back(std::move(i));
  }
  for (const config::Posture& po : p.postures) m.postures().push_back(posture_target(po));
  for (Vec2 v : p.base_of_support_mm) m.base_of_support_mm().push_back(vec(v));
  m.limits().hardware_pw_max_us(static_cast<std::uint16_t>(p.limits.hardware_pw_max_us));
  m.limits().pulse_frequency_hz(p.limits.pulse_frequency_hz);
  m.limits().slew_limit_us_per_s(p.limits.slew_limit_us_per_s);
  m.limits().standing_time_limit_s(p.limits.standing_time_limit_s);
  // Keep the end of a long path: the file name is what identifies it.
  const std::string& f = p.source_file;
  assign(m.source_file(), f.size() > 255 ? std::string_view(f).substr(f.size() - 255) : f);
  return m;
}

void fill_display_geometry(const config::Profile& p, msg::DisplayState& out) {
  check_profile_fits(p);
  out.base_of_support_mm().clear();
  for (Vec2 v : p.base_of_support_mm) out.base_of_support_mm().push_back(vec(v));
  out.postures().clear();
  for (const config::Posture& po : p.postures) out.postures().push_back(posture_target(po));
}

DisplayTick DisplayTick::of(const app::TickRecord& rec) {
  return DisplayTick{rec.t, rec.tick, rec.state, rec.target_mm, rec.cop_valid, rec.cop_mm};
}

void fill_display_tick(const DisplayTick& d, msg::DisplayState& out) {
  out.t_ns(d.t);
  out.tick(d.tick);
  assign(out.state(), states::to_string(d.state));
  out.current_target_mm(vec(d.target_mm));
  out.cop_valid(d.cop_valid);
  out.cop_mm(vec(d.cop_mm));
}

}  // namespace stance::telemetry
