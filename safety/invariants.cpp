#include "safety/invariants.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "safety/text.hpp"

namespace stance::safety {

std::string_view to_string(Invariant i) {
  switch (i) {
    case Invariant::channel_map: return "channel_map";
    case Invariant::pw_range: return "pw_range";
    case Invariant::amplitude: return "amplitude";
    case Invariant::charge: return "charge";
    case Invariant::stim_off: return "stim_off";
    case Invariant::zero_in_sit: return "zero_in_sit";
    case Invariant::closed_loop_floor: return "closed_loop_floor";
    case Invariant::slew: return "slew";
  }
  return "?";
}

InvariantChecker::InvariantChecker(const config::Profile& profile)
    : slew_us_per_s_(profile.limits.slew_limit_us_per_s) {
  for (const config::Muscle& m : profile.muscles) {
    const config::ElectrodeLimits& e = profile.limits.of(m.electrode);
    limits_.push_back({m.channel, std::min(m.p_max_us, profile.limits.hardware_pw_max_us),
                       m.amplitude_ma, e.amplitude_max_ma, e.charge_max_uc, m.electrode_area_mm2,
                       m.function == config::MuscleFunction::controlled, m.name,
                       m.joint_floor_us()});
  }
  previous_pw_.assign(limits_.size(), 0);
  violations_.reserve(limits_.size());
}

void InvariantChecker::violate(std::size_t i, Invariant inv, std::string detail) {
  const std::string who = i < limits_.size() ? limits_[i].name + ": " : std::string();
  violations_.push_back({i, inv, who + std::move(detail)});
}

const std::vector<InvariantViolation>& InvariantChecker::check(const SafeStimCommand& command,
                                                               const InterlockContext& ctx) {
  violations_.clear();
  const auto& ch = command.channels();
  if (ch.size() != limits_.size()) {
    violate(limits_.size(), Invariant::channel_map,
            std::to_string(ch.size()) + " channels commanded, the profile has " +
                std::to_string(limits_.size()));
    return violations_;
  }
  // The first command starts from the stimulator's off state with no time elapsed.
  const Nanos elapsed = have_previous_ ? std::max<Nanos>(command.stamp() - previous_stamp_, 0) : 0;
  const double budget = std::floor(slew_us_per_s_ * to_seconds(elapsed));

  for (std::size_t i = 0; i < ch.size(); ++i) {
    const Limits& l = limits_[i];
    const int pw = ch[i].pw_us;
    const auto pw_text = [pw] { return std::to_string(pw) + " us"; };  // only on a violation
    if (ch[i].channel != l.channel) {
      violate(i, Invariant::channel_map,
              "channel " + std::to_string(ch[i].channel) + " where " + std::to_string(l.channel) +
                  " is configured");
    }
    if (pw < 0 || pw > l.pw_max_us) {
      violate(i, Invariant::pw_range, pw_text() + " outside [0, " + std::to_string(l.pw_max_us) + "] us");
    }
    if (!(ch[i].amplitude_ma == l.amplitude_ma) || !(ch[i].amplitude_ma <= l.amplitude_max_ma)) {
      violate(i, Invariant::amplitude,
              detail::fixed(ch[i].amplitude_ma, 3) + " mA where the constant " +
                  detail::fixed(l.amplitude_ma, 3) + " mA (limit " +
                  detail::fixed(l.amplitude_max_ma, 1) + " mA) is configured");
    }
    const double q = config::charge_per_phase_uc(ch[i].amplitude_ma, pw);
    if (!(q <= l.charge_max_uc) || (l.area_mm2 && !config::within_shannon_limit(q, *l.area_mm2))) {
      violate(i, Invariant::charge,
              detail::fixed(q, 3) + " uC per phase above the electrode's limit " +
                  detail::fixed(l.charge_max_uc, 3) + " uC" +
                  (l.area_mm2 ? " or Shannon's k = 1.85" : ""));
    }
    const bool zero_demanded = ctx.stim_off || ctx.zero_required;
    if (ctx.stim_off && pw != 0) violate(i, Invariant::stim_off, pw_text() + " during stim_off");
    if (!ctx.stim_off && ctx.zero_required && pw != 0) {
      violate(i, Invariant::zero_in_sit, pw_text() + " in sit outside the ramps");
    }
    const int prev = previous_pw_[i];
    const int step = pw - prev;
    const bool exempt = zero_demanded && pw == 0;
    if (!exempt && std::abs(step) > budget) {
      violate(i, Invariant::slew,
              "changed by " + std::to_string(step) + " us in " + detail::ms(elapsed) +
                  " (limit " + detail::fixed(slew_us_per_s_, 0) + " us/s)");
    }
    // The floor by controller (interlock.hpp): the CoP mode's baseline on controlled muscles,
    // the joint mode's joint_min_us on every muscle, the lower of both during a blend.
    const bool has_base = i < ctx.baseline_us.size() && std::isfinite(ctx.baseline_us[i]);
    const double base = has_base ? ctx.baseline_us[i] : 0.0;
    bool floored = false;
    double floor_wish = 0.0;
    switch (ctx.floor_mode) {
      case FloorMode::cop: floored = l.controlled && has_base; floor_wish = base; break;
      case FloorMode::joint: floored = true; floor_wish = l.joint_floor_us; break;
      case FloorMode::blend:
        floored = l.controlled && has_base;
        floor_wish = std::min(base, double(l.joint_floor_us));
        break;
    }
    if (!zero_demanded && ctx.closed_loop && floored) {
      const double floor_us = std::min(std::max(floor_wish, 0.0), double(l.pw_max_us));
      const int floor_pw = static_cast<int>(std::lround(floor_us));
      const bool rising_at_limit = step > 0 && step == static_cast<int>(budget);
      if (pw < floor_pw && !rising_at_limit) {
        violate(i, Invariant::closed_loop_floor,
                pw_text() + " below " +
                    (ctx.floor_mode == FloorMode::cop     ? std::string("the baseline ")
                     : ctx.floor_mode == FloorMode::joint ? std::string("joint_min_us ")
                                                          : std::string("the blend's floor ")) +
                    std::to_string(floor_pw) + " us in closed loop");
      }
    }
  }
  return violations_;
}

void InvariantChecker::note_written(const SafeStimCommand& command) {
  const auto& ch = command.channels();
  for (std::size_t i = 0; i < previous_pw_.size(); ++i) {
    previous_pw_[i] = i < ch.size() ? ch[i].pw_us : 0;
  }
  previous_stamp_ = command.stamp();
  have_previous_ = true;
}

}  // namespace stance::safety
