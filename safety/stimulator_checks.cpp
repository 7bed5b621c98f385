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
  // Swap rather than copy into a fresh vector: both buffers keep their capacity.
  before_last_.swap(last_);
  last_.assign(command.channels().begin(), command.channels().end());
  written_ = std::min(written_ + 1, 2);
}

bool StimulatorChecks::last_written_nonzero() const {
  return written_ > 0 &&
         std::any_of(last_.begin(), last_.end(), [](const ChannelCommand& c) { return c.pw_us > 0; });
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

  const bool applied_nonzero = std::any_of(status.channels.begin(), status.channels.end(),
                                           [](const ChannelStatus& c) { return c.applied_pw_us > 0; });
  const bool output_active = !ctx.seated || last_written_nonzero() || applied_nonzero;

  std::size_t bad = status.channels.size();
  for (std::size_t i = 0; i < status.channels.size() && bad == status.channels.size(); ++i) {
    const ChannelState st = status.channels[i].state;
    const bool commanded = written_ > 0 && i < last_.size() && last_[i].pw_us > 0;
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
  if (!output_active || written_ == 0) {
    flags.lower(FlagId::stimulator_readback_mismatch);
    return;
  }
  std::string why = disagreement(status, last_);
  if (!why.empty() && written_ > 1 && disagreement(status, before_last_).empty()) why.clear();
  flags.update(FlagId::stimulator_readback_mismatch, !why.empty(), now, [&] { return why; });
}

}  // namespace stance::safety
