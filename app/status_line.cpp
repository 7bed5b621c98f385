#include "app/status_line.hpp"

#include <fmt/format.h>

#include <cmath>

namespace stance::app {

std::string format_status_line(const TickRecord& r) {
  const double walker = std::sqrt(r.walker_n.x * r.walker_n.x + r.walker_n.y * r.walker_n.y +
                                  r.walker_n.z * r.walker_n.z);
  std::string cop = r.cop_valid ? fmt::format("({:7.1f},{:7.1f}) mm", r.cop_mm.x, r.cop_mm.y)
                                : std::string("(  invalid     ) mm");
  std::string s = fmt::format("t={:8.2f} s  {:<11} {:<4} CoP {}  target ({:6.1f},{:6.1f}) mm  "
                              "walker {:6.1f} N  feedback {}",
                              to_seconds(r.t), states::to_string(r.state), r.ramp ? "ramp" : "",
                              cop, r.target_mm.x, r.target_mm.y, walker,
                              r.feedback_on ? "on" : "off");
  if (r.action != safety::FaultAction::none) s += fmt::format("  action {}", safety::to_string(r.action));
  if (r.pull_dir) s += fmt::format("  pull {} {:.1f} N", to_string(*r.pull_dir), r.pull_n);
  return s;
}

std::string format_event(const states::Event& e) {
  std::string s = fmt::format("[{:8.2f} s] {}", to_seconds(e.t), states::to_string(e.kind));
  if (e.kind == states::Event::Kind::transition || e.kind == states::Event::Kind::fault_raised ||
      e.kind == states::Event::Kind::fault_cleared) {
    s += fmt::format(" {} -> {}", states::to_string(e.from), states::to_string(e.to));
  }
  s += fmt::format(": {}", states::to_string(e.why.code));
  if (!e.why.text.empty()) s += ": " + e.why.text;
  if (!e.command.empty()) s += " (command: " + e.command + ")";
  return s;
}

std::string format_summary(const SessionSummary& s) {
  std::string out = "summary:\n";
  out += fmt::format("  stayed upright   {}\n", s.stayed_upright ? "yes" : "no");
  if (s.fell_at_s) out += fmt::format("  fell at          {:.2f} s ({})\n", *s.fell_at_s, s.fall_reason);
  out += fmt::format("  quiet CoP RMS    {:.2f} mm over {:.1f} s\n", s.cop_rms_mm, s.quiet_s);
  out += fmt::format("  peak CoP change  {:.2f} mm\n", s.peak_cop_mm);
  out += fmt::format("  peak walker      {:.1f} N\n", s.peak_walker_n);
  out += fmt::format("  pulls            {}\n", s.pulls);
  out += fmt::format("  clamped ticks    {}\n", s.clamped_ticks);
  out += fmt::format("  final state      {} at {:.2f} s\n", s.final_state, s.duration_s);
  if (s.timing) {
    const SessionSummary::Timing& t = *s.timing;
    out += fmt::format("  tick start late  p50 {:.0f} us, p99 {:.0f} us, p99.9 {:.0f} us, max {:.0f} us "
                       "({} ticks, {}; {} over a period late)\n",
                       t.late_p50_us, t.late_p99_us, t.late_p999_us, t.late_max_us, t.ticks,
                       t.rt_priority > 0 ? fmt::format("SCHED_FIFO {}", t.rt_priority)
                                         : std::string("time-shared"),
                       t.late_by_a_period);
    out += fmt::format("  tick work        p50 {:.0f} us, p99 {:.0f} us, max {:.0f} us ({} over a period)\n",
                       t.took_p50_us, t.took_p99_us, t.took_max_us, t.overran);
  }
  return out;
}

}  // namespace stance::app
