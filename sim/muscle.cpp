#include "sim/muscle.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <utility>

namespace stance::sim {

namespace {

struct ParsedName {
  Side side;
  std::string abbrev;
};

ParsedName parse_muscle_name(const std::string& name) {
  const auto bad = [&] {
    return std::invalid_argument("simulated subject: muscle name '" + name +
                                 "' is not <r|l>_<abbrev>[_<n>] (design.md)");
  };
  if (name.size() < 4 || (name[0] != 'r' && name[0] != 'l') || name[1] != '_') throw bad();
  const std::size_t end = name.find('_', 2);
  std::string abbrev = name.substr(2, end == std::string::npos ? std::string::npos : end - 2);
  if (end != std::string::npos) {
    const std::string index = name.substr(end + 1);
    if (index.empty() || !std::all_of(index.begin(), index.end(),
                                      [](char c) { return c >= '0' && c <= '9'; })) {
      throw bad();
    }
  }
  return {name[0] == 'r' ? Side::right : Side::left, abbrev};
}

}  // namespace

double recruitment_of(const MuscleUnit& m, double pw_us, double amplitude_ma) {
  if (!(amplitude_ma > 0.0) || !(m.calibrated_amplitude_ma > 0.0) || !(pw_us > 0.0)) return 0.0;
  const double effective_pw = pw_us * amplitude_ma / m.calibrated_amplitude_ma;
  return std::clamp((effective_pw - m.threshold_us) / (m.saturation_us - m.threshold_us), 0.0,
                    1.0);
}

MuscleBank::MuscleBank(const std::vector<config::Muscle>& muscles, const MuscleParams& params)
    : params_(params) {
  if (!(params.rise_s > 0.0) || !(params.fall_s > 0.0) ||
      !(params.electromechanical_delay_s >= 0.0)) {
    throw std::invalid_argument(
        "simulated subject: muscle rise/fall times must be > 0 and the delay >= 0");
  }
  delay_ = from_seconds(params.electromechanical_delay_s);
  std::map<std::pair<Side, std::string>, int> electrodes;
  std::map<int, std::string> channels;
  for (const config::Muscle& m : muscles) {
    const ParsedName parsed = parse_muscle_name(m.name);
    MuscleUnit u;
    u.name = m.name;
    u.side = parsed.side;
    u.group = &muscle_group(parsed.abbrev);
    u.channel = m.channel;
    u.threshold_us = m.threshold_us;
    u.saturation_us = m.saturation_us;
    u.calibrated_amplitude_ma = m.amplitude_ma;
    u.surface = m.electrode == config::Electrode::surface;
    u.share = electrode_fraction(parsed.abbrev, m.electrode) * m.strength_scale;
    if (!(u.saturation_us > u.threshold_us) || u.threshold_us < 0.0) {
      throw std::invalid_argument("simulated subject: muscle " + m.name + ": saturation_us (" +
                                  std::to_string(m.saturation_us) +
                                  ") must exceed threshold_us (" +
                                  std::to_string(m.threshold_us) + ") >= 0");
    }
    if (const auto [it, fresh] = channels.emplace(m.channel, m.name); !fresh) {
      throw std::invalid_argument("simulated subject: channel " + std::to_string(m.channel) +
                                  " is used by both " + it->second + " and " + m.name);
    }
    for (std::size_t a = 0; a < u.group->action_count; ++a) {
      const MuscleAction& act = u.group->actions[a];
      u.angle_curves[a] = angle_curve(act.dof, act.max_moment_nm > 0.0);
    }
    ++electrodes[{parsed.side, parsed.abbrev}];
    units_.push_back(std::move(u));
  }
  for (MuscleUnit& u : units_) {
    u.share *= 1.0 / electrodes[{u.side, std::string(u.group->abbrev)}];
  }
  constexpr int kLookupChannels = 1024;
  const bool small = std::all_of(units_.begin(), units_.end(), [](const MuscleUnit& u) {
    return u.channel >= 0 && u.channel <= kLookupChannels;
  });
  if (small) {
    int highest = 0;
    for (const MuscleUnit& u : units_) highest = std::max(highest, u.channel);
    index_by_channel_.assign(static_cast<std::size_t>(highest) + 1, units_.size());
    for (std::size_t i = 0; i < units_.size(); ++i) {
      index_by_channel_[static_cast<std::size_t>(units_[i].channel)] = i;
    }
  }
  pending_.resize(units_.size());
  delayed_pw_.assign(units_.size(), 0.0);
  delayed_amplitude_.assign(units_.size(), 0.0);
}

std::size_t MuscleBank::index_of_channel(int channel) const {
  if (!index_by_channel_.empty()) {
    const auto slot = static_cast<std::size_t>(channel);
    return channel >= 0 && slot < index_by_channel_.size() ? index_by_channel_[slot] : units_.size();
  }
  for (std::size_t i = 0; i < units_.size(); ++i) {
    if (units_[i].channel == channel) return i;
  }
  return units_.size();
}

void MuscleBank::command(int channel, int pw_us, double amplitude_ma, Nanos at) {
  const std::size_t i = index_of_channel(channel);
  if (i == units_.size()) {
    throw std::invalid_argument("simulated stimulator: channel " + std::to_string(channel) +
                                " is not in the profile");
  }
  if (pw_us < 0 || !(amplitude_ma >= 0.0) || !std::isfinite(amplitude_ma)) {
    throw std::invalid_argument("simulated stimulator: channel " + std::to_string(channel) +
                                " (" + units_[i].name + "): PW " + std::to_string(pw_us) +
                                " us / amplitude " + std::to_string(amplitude_ma) +
                                " mA is negative or not finite");
  }
  units_[i].applied_pw_us = pw_us;
  units_[i].applied_amplitude_ma = amplitude_ma;
  pending_[i].push_back({at + delay_, pw_us, amplitude_ma});
}

void MuscleBank::step(Nanos t, double dt_s) {
  if (dt_s != factors_dt_s_) {
    rise_factor_ = 1.0 - std::exp(-dt_s / params_.rise_s);
    fall_factor_ = 1.0 - std::exp(-dt_s / params_.fall_s);
    factors_dt_s_ = dt_s;
  }
  const double rise = rise_factor_;
  const double fall = fall_factor_;
  for (std::size_t i = 0; i < units_.size(); ++i) {
    MuscleUnit& u = units_[i];
    auto& queue = pending_[i];
    if (!queue.empty() && queue.front().effective_at <= t) {
      while (!queue.empty() && queue.front().effective_at <= t) {
        delayed_pw_[i] = queue.front().pw_us;
        delayed_amplitude_[i] = queue.front().amplitude_ma;
        queue.pop_front();
      }
      // Recruitment is a function of the delayed output alone: it changes only here (it starts
      // at recruitment_of(u, 0, 0) = 0, the MuscleUnit default).
      u.recruitment = recruitment_of(u, delayed_pw_[i], delayed_amplitude_[i]);
    }
    u.activation += (u.recruitment > u.activation ? rise : fall) * (u.recruitment - u.activation);
    if (params_.fatigue) {
      const double t_fat = u.surface ? params_.fatigue_surface_s : params_.fatigue_implanted_s;
      const double a = u.activation;
      u.fitness += dt_s * ((params_.fitness_floor - u.fitness) * a / t_fat +
                           (1.0 - u.fitness) * (1.0 - a) / params_.recovery_s);
      u.fitness = std::clamp(u.fitness, params_.fitness_floor, 1.0);
    }
  }
}

}  // namespace stance::sim
