#include "safety/stimulator_checks.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "safety/text.hpp"

namespace stance::safety {

using detail::fixed;

StimulatorChecks::StimulatorChecks(const SafetyConfig& config, const config::Profile& profile)
    : config_(config) {
  for (const config::Muscle& m : profile.muscles) muscle_names_.push_back(m.name);
}

void StimulatorChecks::note_written(const SafeStimCommand& command) {
  // Assign into the ring's slots: once every slot has been used, no write allocates.
  newest_ = (newest_ + 1) % kHistory;
  history_[static_cast<std::size_t>(newest_)].assign(command.channels().begin(),
                                                     command.channels().end());
  written_ = std::min(written_ + 1, kHistory);
}

const std::vector<ChannelCommand>& StimulatorChecks::written_ago(int age) const {
  return history_[static_cast<std::size_t>((newest_ - age + kHistory) % kHistory)];
}

bool StimulatorChecks::last_written_nonzero() const {
  if (written_ == 0) return false;
  const std::vector<ChannelCommand>& last = written_ago(0);
  return std::any_of(last.begin(), last.end(), [](const ChannelCommand& c) { return c.pw_us > 0; });
}

std::string StimulatorChecks::channel_label(std::size_t i, int channel) const {
  std::string s = "stimulator channel " + std::to_string(channel);
  if (i < muscle_names_.size()) s += " (" + muscle_names_[i] + ")";
  return s;
}

std::string StimulatorChecks::disagreement(const StimulatorStatus& status,
                                           const std::vector<ChannelCommand>& c) const {
  if (status.channels.size() != c.size()) {
    return "stimulator reports " + std::to_string(status.channels.size()) + " channels, " +
           std::to_string(c.size()) + " were commanded";
  }
  for (std::size_t i = 0; i < c.size(); ++i) {
    const ChannelStatus& s = status.channels[i];
    if (s.channel != c[i].channel) {
      return "stimulator reports channel " + std::to_string(s.channel) + " where channel " +
             std::to_string(c[i].channel) + " was commanded";
    }
    if (std::abs(s.applied_pw_us - c[i].pw_us) > config_.readback_pw_tolerance_us) {
      return channel_label(i, s.channel) + " applied " + std::to_string(s.applied_pw_us) +
             " us, commanded " + std::to_string(c[i].pw_us) + " us";
    }
    // Amplitude matters only where a pulse is delivered.
    const bool pulsing = s.applied_pw_us > 0 || c[i].pw_us > 0;
    if (pulsing && !(std::fabs(s.applied_amplitude_ma - c[i].amplitude_ma) <=
                     config_.readback_amplitude_tolerance_ma)) {
      return channel_label(i, s.channel) + " applied " + fixed(s.applied_amplitude_ma, 2) +
             " mA, commanded " + fixed(c[i].amplitude_ma, 2) + " mA";
    }
  }
  return {};
}

void StimulatorChecks::run(const StimulatorStatus& status, const CheckContext& ctx,
                           SafetyFlags& flags) {
  const Nanos now = ctx.now;
  flags.update(FlagId::stimulator_device_error, status.device_error, now, [&status] {
    return status.device_error_reason.empty()
               ? std::string("stimulator reports a device error")
               : "stimulator reports a device error: " + status.device_error_reason;
  });
  // Not a stimulator fault: nothing says its output is wrong, only that it cannot be heard
  // (or reached). Its own keep-alive holds the baseline it was given; commanding zero would
  // drop a standing subject the moment the link returns. The default action is hold_baseline,
  // as for a stale stimulator status (config/safety.toml).
  flags.update(FlagId::stimulator_link_lost, status.link_lost, now, [&status] {
    return "link to the stimulator lost: " + status.link_lost_reason;
  });

  const bool applied_nonzero = std::any_of(status.channels.begin(), status.channels.end(),
                                           [](const ChannelStatus& c) { return c.applied_pw_us > 0; });
  const bool output_active = !ctx.seated || last_written_nonzero() || applied_nonzero;

  std::size_t bad = status.channels.size();
  for (std::size_t i = 0; i < status.channels.size() && bad == status.channels.size(); ++i) {
    const ChannelState st = status.channels[i].state;
    const bool commanded =
        written_ > 0 && i < written_ago(0).size() && written_ago(0)[i].pw_us > 0;
    if (st == ChannelState::electrode_error || st == ChannelState::output_error ||
        (st == ChannelState::off && commanded)) {
      bad = i;
    }
  }
  flags.update(FlagId::stimulator_channel_error, output_active && bad < status.channels.size(), now,
               [&] {
                 const ChannelState st = status.channels[bad].state;
                 return channel_label(bad, status.channels[bad].channel) + " reports " +
                        (st == ChannelState::electrode_error ? "an electrode error"
                         : st == ChannelState::output_error  ? "an output error"
                                                             : "off while commanded above 0");
               });

  // Readback only on a new status: an old one is the stale check's business, and comparing
  // it with newer commands would call staleness a mismatch.
  const bool new_status = !have_status_ || status.stamp != last_status_stamp_;
  have_status_ = true;
  last_status_stamp_ = status.stamp;
  if (!new_status) return;
  if (!output_active || written_ == 0 || status.self_holding) {
    flags.lower(FlagId::stimulator_readback_mismatch);
    return;
  }
  // Compare with the write the values answer: the one the device names (a CAN stimulator
  // echoes its command sequence, so a late status on a busy bus is still compared with the
  // command it reflects), else the newest. Its neighbours are accepted too: the values and the
  // echo travel in different frames and one may be a SYNC ahead of the other, and a device
  // that names nothing may lag one tick.
  const int age = status.readback_age >= 0 ? status.readback_age : 0;
  if (age >= written_) {
    // It answers a write from before this monitor's record (bring-up): nothing to compare.
    flags.lower(FlagId::stimulator_readback_mismatch);
    return;
  }
  std::string why = disagreement(status, written_ago(age));
  for (const int other : {age + 1, age - 1}) {
    if (why.empty()) break;
    if (other >= 0 && other < written_ && disagreement(status, written_ago(other)).empty()) {
      why.clear();
    }
  }
  flags.update(FlagId::stimulator_readback_mismatch, !why.empty(), now, [&] { return why; });
}

}  // namespace stance::safety
