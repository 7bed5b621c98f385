#include "app/session_summary.hpp"

#include <nlohmann/json.hpp>

#include <cmath>

namespace stance::app {

void SummaryBuilder::add(const TickRecord& r) {
  const double t = to_seconds(r.t);
  partial_.duration_s = t;
  partial_.final_state = std::string(states::to_string(r.state));
  if (r.clamped) ++partial_.clamped_ticks;
  const bool pulling_now = r.pull_dir.has_value();
  if (pulling_now && !pulling_) {
    ++partial_.pulls;
    if (!first_pull_at_s_) first_pull_at_s_ = t;
  }
  pulling_ = pulling_now;

  const bool standing = r.state != states::State::sit && r.state != states::State::fault;
  if (!standing) {
    ramp_done_at_s_.reset();
    return;
  }
  if (r.ramp && !ramp_done_at_s_) return;  // still rising
  if (!ramp_done_at_s_) ramp_done_at_s_ = t;
  if (!r.cop_valid) return;
  const bool quiet = !first_pull_at_s_ && t >= *ramp_done_at_s_ + settle_s_;
  const double walker = std::sqrt(r.walker_n.x * r.walker_n.x + r.walker_n.y * r.walker_n.y +
                                  r.walker_n.z * r.walker_n.z);
  standing_.push_back({t, r.cop_mm, walker, quiet});
}

void SummaryBuilder::set_fall(std::optional<double> fell_at_s, std::string reason) {
  partial_.stayed_upright = !fell_at_s.has_value();
  partial_.fell_at_s = fell_at_s;
  partial_.fall_reason = std::move(reason);
}

SessionSummary SummaryBuilder::finish() const {
  SessionSummary s = partial_;
  Vec2 mean{};
  std::size_t n = 0;
  double first = 0.0, last = 0.0;
  for (const Sample& x : standing_) {
    if (!x.quiet) continue;
    if (n == 0) first = x.t_s;
    last = x.t_s;
    mean.x += x.cop_mm.x;
    mean.y += x.cop_mm.y;
    ++n;
  }
  if (n > 0) {
    mean.x /= static_cast<double>(n);
    mean.y /= static_cast<double>(n);
    double ss = 0.0;
    for (const Sample& x : standing_) {
      const double dx = x.cop_mm.x - mean.x;
      const double dy = x.cop_mm.y - mean.y;
      const double d2 = dx * dx + dy * dy;
      if (x.quiet) ss += d2;
      s.peak_cop_mm = std::max(s.peak_cop_mm, std::sqrt(d2));
    }
    s.cop_rms_mm = std::sqrt(ss / static_cast<double>(n));
    s.quiet_s = last - first;
  }
  for (const Sample& x : standing_) s.peak_walker_n = std::max(s.peak_walker_n, x.walker_n);
  return s;
}

SessionSummary::Timing summarize(const TickTiming& t, int rt_priority) {
  const auto us = [](Nanos v) { return static_cast<double>(v) / 1e3; };
  SessionSummary::Timing out;
  out.ticks = t.lateness.count();
  out.rt_priority = rt_priority;
  out.late_p50_us = us(t.lateness.percentile(0.5));
  out.late_p99_us = us(t.lateness.percentile(0.99));
  out.late_p999_us = us(t.lateness.percentile(0.999));
  out.late_max_us = us(t.lateness.max());
  out.took_p50_us = us(t.duration.percentile(0.5));
  out.took_p99_us = us(t.duration.percentile(0.99));
  out.took_max_us = us(t.duration.max());
  out.late_by_a_period = t.late_by_a_period;
  out.overran = t.overran;
  return out;
}

std::string to_json(const SessionSummary& s) {
  nlohmann::ordered_json j;
  j["stayed_upright"] = s.stayed_upright;
  j["fell_at_s"] = s.fell_at_s ? nlohmann::ordered_json(*s.fell_at_s) : nlohmann::ordered_json();
  j["fall_reason"] = s.fall_reason;
  j["cop_rms_mm"] = s.cop_rms_mm;
  j["peak_cop_mm"] = s.peak_cop_mm;
  j["peak_walker_n"] = s.peak_walker_n;
  j["quiet_standing_s"] = s.quiet_s;
  j["pulls"] = s.pulls;
  j["clamped_ticks"] = s.clamped_ticks;
  j["duration_s"] = s.duration_s;
  j["final_state"] = s.final_state;
  j["model"] = s.model ? nlohmann::ordered_json(std::string(sim::to_string(*s.model)))
                       : nlohmann::ordered_json();  // hardware: no simulated subject
  if (s.timing) {
    const SessionSummary::Timing& t = *s.timing;
    nlohmann::ordered_json tj;
    tj["ticks"] = t.ticks;
    tj["rt_priority"] = t.rt_priority;
    tj["late_us"] = {{"p50", t.late_p50_us}, {"p99", t.late_p99_us}, {"p999", t.late_p999_us},
                     {"max", t.late_max_us}};
    tj["took_us"] = {{"p50", t.took_p50_us}, {"p99", t.took_p99_us}, {"max", t.took_max_us}};
    tj["late_by_a_period"] = t.late_by_a_period;
    tj["overran"] = t.overran;
    j["timing"] = tj;
  } else {
    j["timing"] = nullptr;  // lock-step: virtual time has no deadlines
  }
  return j.dump(2) + "\n";
}

}  // namespace stance::app
