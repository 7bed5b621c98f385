#pragma once
// The stimulator over CAN (stim_protocol.hpp): write() accepts only the interlock's
// SafeStimCommand and sends it as the command PDOs; read() reports what the stimulator says
// it applied, per channel in profile order, with device_error when it cannot be trusted
// (heartbeat lost, keep-alive tripped, an emergency, bus-off, readback stale).
//
// Bring-up: configure() waits for the stimulator's heartbeat, checks its channel count and PW
// maximum (SDO read) against the profile, and writes the keep-alive times and the controller's
// heartbeat as its consumer heartbeat (SDO write); activate() sends NMT start. deactivate()
// sends zero on every channel and NMT enter pre-operational.
#include <vector>

#include "config/profile.hpp"
#include "drivers/interfaces.hpp"
#include "drivers/socketcan/node_link.hpp"
#include "drivers/socketcan/sdo_channel.hpp"
#include "drivers/socketcan/stim_protocol.hpp"

namespace stance::can {

class CanStimulator final : public drivers::Stimulator {
 public:
  CanStimulator(CanMaster& master, const config::Profile& profile);
  std::string_view device_name() const override { return "can_stimulator"; }

  // The keep-alive baseline (RPDO2): what the stimulator holds if this controller falls
  // silent. Also an interlock output. Sent when it changed, at most every
  // NetworkLayout::baseline_period (and once a second regardless).
  drivers::IoResult write_keepalive_baseline(const safety::SafeStimCommand& baseline);

  stim::StimMode mode() const { return state_.mode; }
  std::uint64_t frames_sent() const { return frames_sent_; }
  // State frames that closed a SYNC's status set with a group missing (the set was dropped).
  std::uint64_t incomplete_status_sets() const { return incomplete_status_sets_; }
  const NodeLink& link() const { return link_; }

 protected:
  drivers::IoResult on_configure() override;
  drivers::IoResult on_activate() override;
  drivers::IoResult on_deactivate() override;
  drivers::IoResult do_write(const safety::SafeStimCommand& command) override;
  drivers::IoResult do_read(StimulatorStatus& status) override;

 private:
  // Per-channel settings (index: channel number - 1) from a command; false with the reason
  // for a channel the stimulator does not have or a PW over its maximum.
  bool settings_of(const safety::SafeStimCommand& c, std::vector<stim::ChannelSetting>& out,
                   std::string& error) const;
  bool send_all(const std::vector<stim::ChannelSetting>& s, int sequence, bool baseline,
                std::string& error);
  // Empty while the link to the stimulator works; else why not (bus-off, its heartbeat lost,
  // its state PDO missing): the stimulator may still be applying what it was last given or
  // holding its keep-alive baseline, and nothing it is told now may reach it.
  std::string link_problem() const;
  // Empty while the stimulator itself can be trusted; else every reason it gives, joined (an
  // emergency, its keep-alive tripped, no longer operational).
  std::string device_problem() const;

  CanMaster& master_;
  const config::Profile& profile_;
  NetworkLayout layout_;
  NodeLink link_;
  SdoChannel sdo_;
  int sequence_ = 0;               // of the next command write, mod 16
  bool written_since_start_ = false;  // a command was written since activation
  std::uint64_t frames_sent_ = 0;

  // A SYNC's answer is one status frame per group, then the state frame with the echoed
  // command sequence. Groups collect in pending_; the state frame commits them to readback_
  // (with its sequence and time) only if every group came, so the values and the sequence
  // they are compared against are always from the same SYNC (a controller that reads while
  // the answer is still arriving must not mix two SYNCs' values with either's sequence).
  std::vector<stim::ChannelReadback> pending_;
  std::uint32_t pending_groups_ = 0;  // bit g: group g's status frame since the last state frame
  std::uint64_t incomplete_status_sets_ = 0;
  std::vector<stim::ChannelReadback> readback_;  // index: channel number - 1
  Nanos readback_at_ = -1;  // of the state frame that committed it; -1: none yet
  int readback_sequence_ = 0;                    // the command sequence it answers
  stim::StateFrame state_{};
  bool state_seen_ = false;
  Nanos state_at_ = 0;
  Nanos active_since_ = 0;

  std::vector<stim::ChannelSetting> last_baseline_;
  Nanos baseline_sent_at_ = 0;
  bool baseline_sent_ = false;
};

}  // namespace stance::can
