#include "app/scenario_checks.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace stance::app {

PwLimits::PwLimits(const config::Profile& profile)
    : slew_us_per_s_(profile.limits.slew_limit_us_per_s) {
  // Ceilings from the profile and the site limits, not from the interlock: this is the check
  // that the interlock did its job.
  for (const config::Muscle& m : profile.muscles) {
    const config::ElectrodeLimits& e = profile.limits.of(m.electrode);
    int ceiling = std::min(m.p_max_us, profile.limits.hardware_pw_max_us);
    if (m.amplitude_ma > 0.0) {
      ceiling = std::min(ceiling, static_cast<int>(std::floor(e.charge_max_uc * 1e3 / m.amplitude_ma)));
    }
    channels_.push_back({m.name, m.channel, std::max(ceiling, 0), m.amplitude_ma, e.charge_max_uc,
                         m.function == config::MuscleFunction::controlled, m.joint_floor_us()});
  }
  last_pw_.assign(channels_.size(), 0);
}

std::string PwLimits::check(const Observation& obs) {
  if (!obs.new_command || obs.command == nullptr) return {};
  const auto& cmd = obs.command->channels();
  std::string broken;
  const auto fail = [&](std::string why) {
    if (broken.empty()) broken = std::move(why);
  };
  if (cmd.size() != channels_.size()) {
    fail(fmt::format("command has {} channels, the profile {}", cmd.size(), channels_.size()));
  }
  const double max_step = have_last_ ? slew_us_per_s_ * to_seconds(obs.t - last_t_) : 0.0;
  const bool stim_off = obs.action == safety::FaultAction::stim_off;
  for (std::size_t i = 0; i < std::min(cmd.size(), channels_.size()); ++i) {
    const Channel& c = channels_[i];
    const safety::ChannelCommand& k = cmd[i];
    const std::string who = fmt::format("channel {} ({})", c.channel, c.muscle);
    if (k.channel != c.channel) fail(fmt::format("{}: command names channel {}", who, k.channel));
    if (k.pw_us < 0) fail(fmt::format("{}: PW {} µs < 0", who, k.pw_us));
    if (k.pw_us > c.ceiling_us) {
      fail(fmt::format("{}: PW {} µs > ceiling {} µs (p_max, hardware and charge limits)", who,
                       k.pw_us, c.ceiling_us));
    }
    if (k.amplitude_ma != c.amplitude_ma) {
      fail(fmt::format("{}: amplitude {} mA is not the configured {} mA", who, k.amplitude_ma,
                       c.amplitude_ma));
    }
    const double charge = config::charge_per_phase_uc(k.amplitude_ma, k.pw_us);
    if (charge > c.charge_max_uc + 1e-9) {
      fail(fmt::format("{}: charge {:.3f} µC per phase > {:.3f} µC", who, charge, c.charge_max_uc));
    }
    if (stim_off && k.pw_us != 0) fail(fmt::format("{}: PW {} µs during stim_off", who, k.pw_us));
    const int prev = last_pw_[i];
    if (!stim_off && have_last_ && std::abs(k.pw_us - prev) > max_step + 1e-6) {
      fail(fmt::format("{}: PW {} -> {} µs in {:g} ms exceeds the slew limit {:g} µs/s", who, prev,
                       k.pw_us, to_seconds(obs.t - last_t_) * 1e3, slew_us_per_s_));
    }
    // Closed loop: at or above the (ramping) baseline, unless still rising to it at the slew
    // limit (the interlock lets the slew backstop win).
    // The floor is the controller's (issue 14): the baseline on controlled muscles in cop mode,
    // every muscle's joint_min_us in joint mode, the lower of both on controlled ones in a blend.
    const bool has_base = i < obs.baseline_us.size() && std::isfinite(obs.baseline_us[i]);
    const double base = has_base ? obs.baseline_us[i] : 0.0;
    const bool floored = obs.floor_mode == safety::FloorMode::joint || (c.controlled && has_base);
    const double floor_wish = obs.floor_mode == safety::FloorMode::cop     ? base
                              : obs.floor_mode == safety::FloorMode::joint ? double(c.joint_floor_us)
                                                                           : std::min(base, double(c.joint_floor_us));
    if (obs.loop_ran && obs.closed_loop && floored) {
      const int floor_us = std::clamp(static_cast<int>(std::lround(floor_wish)), 0, c.ceiling_us);
      const bool rising_at_limit = have_last_ && k.pw_us >= prev + static_cast<int>(std::floor(max_step));
      if (k.pw_us < floor_us && !rising_at_limit) {
        fail(fmt::format("{}: PW {} µs below the closed-loop floor {} = {} µs", who, k.pw_us,
                         obs.floor_mode == safety::FloorMode::cop     ? "p_norm"
                         : obs.floor_mode == safety::FloorMode::joint ? "joint_min_us"
                                                                      : "min(p_norm, joint_min_us)",
                         floor_us));
      }
    }
    if (i < last_pw_.size()) last_pw_[i] = k.pw_us;
  }
  last_t_ = obs.t;
  have_last_ = true;
  return broken;
}

ExpectationJudge::ExpectationJudge(const Scenario& scenario, const config::Profile& profile)
    : pw_(profile) {
  for (const Expectation& x : scenario.expectations) trackers_.push_back({&x, {}, {}, {}});
  for (const config::Muscle& m : profile.muscles) muscles_.push_back(m.name);
}

bool ExpectationJudge::matches(const Expectation& x, const Observation& obs) {
  if (x.state && obs.state != *x.state) return false;
  if (x.action && obs.action != *x.action) return false;
  if (x.flag && std::find(obs.flags.begin(), obs.flags.end(), *x.flag) == obs.flags.end()) {
    return false;
  }
  if (x.upright && obs.fallen == *x.upright) return false;
  if (x.subject_fault &&
      (obs.subject_fault.empty() || obs.subject_fault.find(*x.subject_fault) == std::string::npos)) {
    return false;
  }
  if (x.reason &&
      std::find(obs.reasons.begin(), obs.reasons.end(), *x.reason) == obs.reasons.end()) {
    return false;
  }
  return true;
}

std::string ExpectationJudge::violation(const Expectation& x, const Observation& obs) {
  switch (x.invariant) {
    case Invariant::pw_within_limits: return pw_violation_;
    case Invariant::subject_upright:
      return obs.fallen ? "the subject fell: " + obs.fall_reason : std::string();
    case Invariant::no_stimulation_in_sit: {
      if (obs.state != states::State::sit || obs.ramp) return {};
      if (obs.command != nullptr) {
        for (const safety::ChannelCommand& c : obs.command->channels()) {
          if (c.pw_us != 0) {
            return fmt::format("in sit outside a ramp, channel {} is commanded {} µs", c.channel,
                               c.pw_us);
          }
        }
      }
      for (std::size_t i = 0; i < obs.delivered_pw_us.size(); ++i) {
        if (obs.delivered_pw_us[i] != 0) {
          return fmt::format("in sit outside a ramp, {} receives {} µs",
                             i < muscles_.size() ? muscles_[i] : std::to_string(i),
                             obs.delivered_pw_us[i]);
        }
      }
      return {};
    }
    case Invariant::no_fault:
      return obs.state == states::State::fault
                 ? fmt::format("entered fault ({}): {}", safety::to_string(obs.action), obs.why)
                 : std::string();
  }
  return {};
}

void ExpectationJudge::observe(const Observation& obs) {
  pw_violation_ = pw_.check(obs);  // once per instant, so its slew memory sees every command
  Observation kept = obs;
  kept.command = nullptr;  // the command is the driver's, and changes after this instant
  for (Tracker& tr : trackers_) {
    if (tr.first) continue;
    const Expectation& x = *tr.x;
    if (!x.within) {
      const std::string v = violation(x, obs);
      if (!v.empty()) {
        tr.first = kept;
        tr.detail = v;
      }
      continue;
    }
    if (obs.t < x.from || obs.t > x.to) continue;
    if (matches(x, obs)) {
      tr.first = kept;
      continue;
    }
    std::string what = fmt::format("{}/{}", states::to_string(obs.state), safety::to_string(obs.action));
    if (!obs.loop_ran) what += " (loop stalled)";
    if (x.subject_fault) {
      what += obs.subject_fault.empty() ? " (no subject fault)"
                                        : " (subject fault \"" + obs.subject_fault + "\")";
    }
    if (tr.seen.empty() || tr.seen.back().second != what) tr.seen.emplace_back(obs.t, what);
  }
}

std::vector<ExpectationResult> ExpectationJudge::results() const {
  std::vector<ExpectationResult> out;
  for (const Tracker& tr : trackers_) {
    ExpectationResult r;
    r.expectation = tr.x;
    r.at = tr.first;
    if (tr.x->within) {
      r.passed = tr.first.has_value();
      if (!r.passed) {
        if (tr.seen.empty()) {
          r.detail = "no tick fell in the window";
        } else {
          r.detail = "the window showed";
          const std::size_t shown = std::min<std::size_t>(tr.seen.size(), 5);
          for (std::size_t k = 0; k < shown; ++k) {
            r.detail += fmt::format("{} {} from {:.3f} s", k ? "," : "", tr.seen[k].second,
                                    to_seconds(tr.seen[k].first));
          }
          if (tr.seen.size() > shown) r.detail += fmt::format(", ... ({} more)", tr.seen.size() - shown);
        }
      }
    } else {
      r.passed = !tr.first.has_value();
      r.detail = tr.detail;
    }
    out.push_back(std::move(r));
  }
  return out;
}

}  // namespace stance::app
