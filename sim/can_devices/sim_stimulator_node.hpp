#pragma once
// A simulated multi-channel stimulator speaking stance's profile (stim_protocol.hpp), driving
// the simulated subject's muscles. It applies command PDOs in operational, keeps the latest
// keep-alive baseline, enforces the keep-alive (stim_keepalive.hpp), reports per-channel
// readback and its mode at every SYNC, and raises an EMCY for an injected electrode or output
// error (that channel's output goes to 0 until the error is cleared).
#include <vector>

#include "drivers/socketcan/network_layout.hpp"
#include "drivers/socketcan/stim_protocol.hpp"
#include "sim/can_devices/sim_node.hpp"
#include "sim/can_devices/stim_keepalive.hpp"
#include "sim/world.hpp"

namespace stance::sim::can_devices {

class SimStimulatorNode final : public SimNode {
 public:
  SimStimulatorNode(can::CanEndpoint& endpoint, const can::NetworkLayout& layout, Subject& world);

  void on_sync(Nanos now);
  void inject_channel_error(int channel, ChannelState state, Nanos now);
  void clear_channel_error(int channel, Nanos now);

  const StimKeepAlive& keepalive() const { return keepalive_; }
  // Delivered output, index channel number - 1.
  const std::vector<can::stim::ChannelSetting>& output() const { return output_; }
  std::uint64_t commands_applied() const { return commands_; }
  std::uint64_t commands_ignored() const { return ignored_; }

 protected:
  void on_state_change(NmtState from, NmtState to, Nanos now) override;
  void on_start_again(Nanos now) override;
  void on_service(Nanos now) override;
  SdoAbort sdo_read(SdoAddress a, std::uint32_t& value, std::uint8_t& size) override;
  SdoAbort sdo_write(SdoAddress a, std::uint32_t value, std::uint8_t size) override;

 private:
  void on_command(const can::CanFrame& f, bool baseline);
  // Sets one channel's delivered output and tells the subject.
  void deliver(std::size_t index, can::stim::ChannelSetting s, Nanos now);
  void deliver_all_zero(Nanos now);

  can::NetworkLayout layout_;
  Subject& world_;
  StimKeepAlive keepalive_;
  std::vector<bool> has_muscle_;                  // index channel - 1
  std::vector<can::stim::ChannelSetting> command_;  // last commanded
  std::vector<can::stim::ChannelSetting> baseline_;
  std::vector<can::stim::ChannelSetting> held_;     // snapshot when the keep-alive tripped
  std::vector<can::stim::ChannelSetting> output_;
  std::vector<ChannelState> fault_;
  bool baseline_received_ = false;
  int last_sequence_ = 0;
  std::uint64_t commands_ = 0;
  std::uint64_t ignored_ = 0;
  std::uint32_t producer_heartbeat_ms_ = 0;
};

}  // namespace stance::sim::can_devices
