#pragma once
// The stimulator's own reports against what was sent (design.md: "output that disagrees with
// what was commanded" is stim_off):
//   stimulator_device_error   - the device reports an error;
//   stimulator_channel_error  - a channel reports an electrode or output error, or off while
//                               commanded above 0;
//   stimulator_readback_mismatch - applied PW or amplitude disagrees with the last command
//                               written, or the channel list differs from it.
// The status is read after each write, so it is compared with the last command written and,
// allowing a stimulator one tick of latency, the one before. While seated with the output at
// zero, channel and channel-map problems are pre-stand failures instead (safety/pre_stand.hpp):
// nothing is being stimulated, and `stand` is refused with the reason.
#include <array>
#include <string>
#include <vector>

#include "config/profile.hpp"
#include "core/stimulation.hpp"
#include "safety/check_context.hpp"
#include "safety/flags.hpp"
#include "safety/safe_stim_command.hpp"
#include "safety/safety_config.hpp"

namespace stance::safety {

class StimulatorChecks {
 public:
  StimulatorChecks(const SafetyConfig& config, const config::Profile& profile);

  // Every command that reached the stimulator (the loop's, Interlock::off, the watchdog's).
  void note_written(const SafeStimCommand& command);
  void run(const StimulatorStatus& status, const CheckContext& ctx, SafetyFlags& flags);

  // Any PW above 0 in the last command written.
  bool last_written_nonzero() const;

 private:
  std::string channel_label(std::size_t i, int channel) const;
  // Empty when the status agrees with the command `c` (within the tolerances).
  std::string disagreement(const StimulatorStatus& status,
                           const std::vector<ChannelCommand>& c) const;

  // The command written `age` writes ago (0 = the newest); age < written_.
  const std::vector<ChannelCommand>& written_ago(int age) const;

  const SafetyConfig& config_;
  std::vector<std::string> muscle_names_;  // profile order
  // The last kHistory commands written, a ring (the CAN stimulator's sequence is mod 16).
  static constexpr int kHistory = 16;
  std::array<std::vector<ChannelCommand>, kHistory> history_;
  int newest_ = 0;   // index of the newest write in history_
  int written_ = 0;  // commands noted so far, up to kHistory
  Nanos last_status_stamp_ = -1;
  bool have_status_ = false;
};

}  // namespace stance::safety
