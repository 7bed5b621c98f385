#include "safety/interlock.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace stance::safety {

std::string_view to_string(ClampRule r) {
  switch (r) {
    case ClampRule::not_finite: return "not_finite";
    case ClampRule::below_zero: return "below_zero";
    case ClampRule::above_ceiling: return "above_ceiling";
    case ClampRule::below_closed_loop_floor: return "below_closed_loop_floor";
    case ClampRule::slew: return "slew";
    case ClampRule::zero_in_sit: return "zero_in_sit";
    case ClampRule::stim_off: return "stim_off";
    case ClampRule::charge: return "charge";
  }
  return "?";
}

std::string_view to_string(FloorMode m) {
  switch (m) {
    case FloorMode::cop: return "cop";
    case FloorMode::joint: return "joint";
    case FloorMode::blend: return "blend";
  }
  return "?";
}

double closed_loop_floor_us(FloorMode mode, bool controlled, double baseline_us,
                            double joint_floor_us) {
  const double base = std::isfinite(baseline_us) ? baseline_us : -1.0;
  switch (mode) {
    case FloorMode::cop: return controlled ? base : -1.0;
    case FloorMode::joint: return joint_floor_us;
    case FloorMode::blend: return controlled ? std::min(base, joint_floor_us) : -1.0;
  }
  return -1.0;
}

bool charge_within_limits(const ChannelBounds& b, int pw_us) {
  const double q = config::charge_per_phase_uc(b.amplitude_ma, pw_us);
  if (!(q <= b.charge_max_uc)) return false;
  return !b.electrode_area_mm2 || config::within_shannon_limit(q, *b.electrode_area_mm2);
}

namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("interlock: " + what);
}

}  // namespace

Interlock::Interlock(const config::Profile& profile)
    : slew_us_per_s_(profile.limits.slew_limit_us_per_s) {
  require(slew_us_per_s_ > 0.0 && std::isfinite(slew_us_per_s_),
          "slew_limit_us_per_s must be finite and > 0");
  require(profile.limits.hardware_pw_max_us > 0, "hardware_pw_max_us must be > 0");
  for (const config::Muscle& m : profile.muscles) {
    const config::ElectrodeLimits& e = profile.limits.of(m.electrode);
    const std::string who = "muscle " + m.name + " (channel " + std::to_string(m.channel) + ")";
    require(std::isfinite(m.amplitude_ma) && m.amplitude_ma >= 0.0,
            who + ": amplitude must be finite and >= 0 mA");
    require(m.amplitude_ma <= e.amplitude_max_ma,
            who + ": amplitude " + std::to_string(m.amplitude_ma) + " mA above the " +
                config::to_string(m.electrode) + " limit " + std::to_string(e.amplitude_max_ma) +
                " mA");
    require(m.p_max_us >= 0, who + ": p_max_us must be >= 0");
    require(m.joint_floor_us() >= 0 && m.joint_floor_us() <= m.p_norm_us,
            who + ": joint_min_us must be in [0, p_norm_us]");
    ChannelBounds b{m.channel, std::min(m.p_max_us, profile.limits.hardware_pw_max_us),
                    m.joint_floor_us(), m.amplitude_ma, m.function == config::MuscleFunction::controlled,
                    e.charge_max_uc, m.electrode_area_mm2};
    // The largest whole µs whose charge passes the same test the per-tick check applies, so
    // the two can never disagree by a rounding error.
    while (b.ceiling_us > 0 && !charge_within_limits(b, b.ceiling_us)) --b.ceiling_us;
    bounds_.push_back(b);
  }
  last_pw_.assign(bounds_.size(), 0);
  clamps_.reserve(bounds_.size() * 2);
}

SafeStimCommand Interlock::apply(std::span<const double> requested, const InterlockContext& ctx) {
  clamps_.clear();
  SafeStimCommand out;
  out.channels_.resize(bounds_.size());
  out.stamp_ = ctx.now;
  out.sequence_ = ++sequence_;

  // Slew budget for this tick; the first command starts from the stimulator's off state.
  const Nanos elapsed = have_last_ ? std::max<Nanos>(ctx.now - last_stamp_, 0) : 0;
  const double max_step = slew_us_per_s_ * to_seconds(elapsed);

  for (std::size_t i = 0; i < bounds_.size(); ++i) {
    const ChannelBounds& b = bounds_[i];
    const double wish = i < requested.size() ? requested[i]
                                             : std::numeric_limits<double>::quiet_NaN();
    auto note = [&](ClampRule rule, int emitted) {
      clamps_.push_back({i, rule, wish, emitted});
    };
    int pw = 0;
    if (ctx.stim_off) {
      pw = 0;
      if (!(wish == 0.0)) note(ClampRule::stim_off, 0);
    } else if (ctx.zero_required) {
      pw = 0;
      if (!(wish == 0.0)) note(ClampRule::zero_in_sit, 0);
    } else {
      if (!std::isfinite(wish)) {
        // Hold what the stimulator already has: neither a jump to zero (drops a standing
        // person) nor an invented value.
        pw = last_pw_[i];
        note(ClampRule::not_finite, pw);
      } else {
        pw = static_cast<int>(std::lround(std::clamp(wish, -1e6, 1e6)));
        if (pw < 0) {
          pw = 0;
          note(ClampRule::below_zero, pw);
        }
      }
      if (pw > b.ceiling_us) {
        pw = b.ceiling_us;
        note(ClampRule::above_ceiling, pw);
      }
      const double floor_wish =
          ctx.closed_loop ? closed_loop_floor_us(ctx.floor_mode, b.controlled,
                                                 i < ctx.baseline_us.size() ? ctx.baseline_us[i] : -1.0,
                                                 b.joint_floor_us)
                          : -1.0;
      if (floor_wish >= 0.0) {
        const int floor_us =
            static_cast<int>(std::lround(std::clamp(floor_wish, 0.0, double(b.ceiling_us))));
        if (pw < floor_us) {
          pw = floor_us;
          note(ClampRule::below_closed_loop_floor, pw);
        }
      }
      // Slew backstop, in µs per second of elapsed time (not per tick).
      const int prev = last_pw_[i];
      const double step = static_cast<double>(pw - prev);
      if (std::fabs(step) > max_step) {
        const int limited = prev + static_cast<int>(std::copysign(std::floor(max_step), step));
        pw = std::clamp(limited, 0, b.ceiling_us);
        note(ClampRule::slew, pw);
      }
    }
    // Charge per phase, re-checked on the value actually emitted (design.md: "checked at
    // load time and at every tick"). The ceiling already guarantees it; this catches a
    // ceiling that was ever wrong rather than trusting it.
    if (!charge_within_limits(b, pw)) {
      while (pw > 0 && !charge_within_limits(b, pw)) --pw;
      note(ClampRule::charge, pw);
    }
    // Amplitude is the configured constant, never anything a request carried.
    out.channels_[i] = {b.channel, pw, b.amplitude_ma};
    last_pw_[i] = pw;
  }
  last_stamp_ = ctx.now;
  have_last_ = true;
  out.clamped_ = !clamps_.empty();
  return out;
}

SafeStimCommand Interlock::off(Nanos now) {
  clamps_.clear();
  SafeStimCommand out;
  out.channels_.resize(bounds_.size());
  out.stamp_ = now;
  out.sequence_ = ++sequence_;
  for (std::size_t i = 0; i < bounds_.size(); ++i) {
    out.channels_[i] = {bounds_[i].channel, 0, bounds_[i].amplitude_ma};
    last_pw_[i] = 0;
  }
  last_stamp_ = now;
  have_last_ = true;
  return out;
}

void Interlock::note_written(const SafeStimCommand& command) {
  const auto& ch = command.channels();
  for (std::size_t i = 0; i < last_pw_.size() && i < ch.size(); ++i) last_pw_[i] = ch[i].pw_us;
  last_stamp_ = command.stamp();
  have_last_ = true;
}

int Interlock::hold_pw(std::size_t i, std::span<const double> baseline_us,
                       const InterlockContext& ctx, Nanos write_after) const {
  if (ctx.stim_off || ctx.zero_required) return 0;
  const ChannelBounds& b = bounds_[i];
  const int prev = last_pw_[i];
  // A missing or non-finite baseline holds what the stimulator has: never an invented value.
  const double base = i < baseline_us.size() ? baseline_us[i] : std::numeric_limits<double>::quiet_NaN();
  int pw = std::isfinite(base)
               ? static_cast<int>(std::lround(std::clamp(base, 0.0, double(b.ceiling_us))))
               : prev;
  const Nanos elapsed = have_last_ ? std::max<Nanos>(write_after - last_stamp_, 0) : 0;
  const double max_step = std::floor(slew_us_per_s_ * to_seconds(elapsed));
  if (std::fabs(double(pw - prev)) > max_step) {
    pw = std::clamp(prev + static_cast<int>(std::copysign(max_step, double(pw - prev))), 0,
                    b.ceiling_us);
  }
  while (pw > 0 && !charge_within_limits(b, pw)) --pw;
  return pw;
}

SafeStimCommand Interlock::hold_command(std::span<const double> baseline_us,
                                        const InterlockContext& ctx, Nanos write_after) {
  SafeStimCommand out;
  refill_hold_command(baseline_us, ctx, write_after, out);
  return out;
}

void Interlock::refill_hold_command(std::span<const double> baseline_us,
                                    const InterlockContext& ctx, Nanos write_after,
                                    SafeStimCommand& out) {
  out.channels_.resize(bounds_.size());
  out.stamp_ = write_after;
  out.sequence_ = ++sequence_;
  out.clamped_ = false;
  for (std::size_t i = 0; i < bounds_.size(); ++i) {
    out.channels_[i] = {bounds_[i].channel, hold_pw(i, baseline_us, ctx, write_after),
                        bounds_[i].amplitude_ma};
  }
}

}  // namespace stance::safety
