#pragma once
// The stimulator over CAN (stim_protocol.hpp): write() accepts only the interlock's
// SafeStimCommand and sends it as the command PDOs; read() reports what the stimulator says
// it applied, per channel in profile order, with device_error when it cannot be trusted
// (an emergency, keep-alive ramping down or off, no longer operational) and link_lost when it
// cannot be heard or reached (bus-off, heartbeat or state PDO missing) or holds its own
// keep-alive baseline.
//
// Taking over after a keep-alive hold (docs/can_protocol.md, "Keep-alive"): when the
// controller was silent (a bus-off, a stalled loop) the stimulator holds the keep-alive
// baseline and ignores commands until NMT start. Nothing says that output is wrong, so it is
// link_lost (hold_baseline), and once the link is back and the newest command equals what the
// stimulator holds, channel by channel, read() sends NMT start: the next command continues
// from exactly the held output, no output changes at the take-over, and the subject is not
// dropped at the end of the hold. The supervisor's fault stays latched until `ack`.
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
  // NMT starts sent to take the stimulator over from its keep-alive hold.
  std::uint64_t keepalive_takeovers() const { return keepalive_takeovers_; }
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
  // emergency, its keep-alive ramping down or off, no longer operational).
  std::string device_problem() const;
  // The stimulator reports keep-alive hold in a fresh state PDO while the link works.
  bool holding_keepalive_baseline() const;
  // Why the stimulator is not following commands while it holds its keep-alive baseline;
  // sends NMT start to take it over when its output equals the newest command.
  std::string take_over_from_keepalive_hold();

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

  std::vector<stim::ChannelSetting> last_written_;  // the newest command sent whole
  std::uint64_t keepalive_takeovers_ = 0;
  Nanos takeover_sent_at_ = -1;

  std::vector<stim::ChannelSetting> last_baseline_;
  Nanos baseline_sent_at_ = 0;
  bool baseline_sent_ = false;
};

}  // namespace stance::can
