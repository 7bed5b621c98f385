#include "sim/can_devices/sim_stimulator_node.hpp"

#include <cmath>

#include "drivers/socketcan/canopen_emcy.hpp"

namespace stance::sim::can_devices {

namespace co = can::canopen;
namespace st = can::stim;

SimStimulatorNode::SimStimulatorNode(can::CanEndpoint& endpoint, const can::NetworkLayout& layout,
                                     Subject& world)
    : SimNode(endpoint, layout.stimulator, layout.heartbeat_period, "stimulator"),
      layout_(layout),
      world_(world),
      keepalive_({layout.heartbeat_timeout, layout.command_timeout, layout.keepalive_hold,
                  layout.keepalive_ramp}) {
  const auto n = static_cast<std::size_t>(layout.stim_channels);
  has_muscle_.assign(n, false);
  for (const config::Muscle& m : world.profile().muscles) {
    if (m.channel >= 1 && m.channel <= layout.stim_channels) {
      has_muscle_[static_cast<std::size_t>(m.channel - 1)] = true;
    }
  }
  command_.assign(n, {});
  baseline_.assign(n, {});
  held_.assign(n, {});
  output_.assign(n, {});
  fault_.assign(n, ChannelState::ok);
  producer_heartbeat_ms_ = static_cast<std::uint32_t>(layout.heartbeat_period / 1'000'000);
  serve_sdo();
  endpoint_.on(co::cob::rpdo1 + layout.stimulator, [this](const can::CanFrame& f) { on_command(f, false); });
  endpoint_.on(co::cob::rpdo2 + layout.stimulator, [this](const can::CanFrame& f) { on_command(f, true); });
  endpoint_.on(co::cob::heartbeat + layout.controller, [this](const can::CanFrame& f) {
    if (const auto h = co::decode_heartbeat(f)) {
      keepalive_.on_controller_heartbeat(f.timestamp);
    } else {
      reject(f, h.error);
    }
  });
}

void SimStimulatorNode::deliver(std::size_t i, st::ChannelSetting s, Nanos now) {
  (void)now;
  if (fault_[i] != ChannelState::ok) s = {};
  output_[i] = s;
  if (!has_muscle_[i]) return;
  world_.apply_stimulation({{static_cast<int>(i) + 1, s.pw_us, st::da_to_ma(s.amplitude_da)}});
}

void SimStimulatorNode::deliver_all_zero(Nanos now) {
  for (std::size_t i = 0; i < output_.size(); ++i) deliver(i, {}, now);
}

void SimStimulatorNode::on_command(const can::CanFrame& f, bool baseline) {
  const can::Decoded<st::CommandFrame> c = st::decode_command(layout_, f, baseline);
  if (!c) {
    reject(f, c.error);
    return;
  }
  if (!operational()) {  // CiA 301: PDOs only in operational
    ++ignored_;
    return;
  }
  const std::size_t first = static_cast<std::size_t>(c->first_channel() - 1);
  if (baseline) {
    for (std::size_t k = 0; k < 3 && first + k < baseline_.size(); ++k) baseline_[first + k] = c->channel[k];
    baseline_received_ = true;
    return;
  }
  if (!keepalive_.on_command(f.timestamp)) {
    ++ignored_;  // latched: the controller must send NMT start to take over again
    return;
  }
  last_sequence_ = c->sequence;
  ++commands_;
  for (std::size_t k = 0; k < 3 && first + k < command_.size(); ++k) {
    command_[first + k] = c->channel[k];
    deliver(first + k, c->channel[k], f.timestamp);
  }
}

void SimStimulatorNode::on_state_change(NmtState from, NmtState to, Nanos now) {
  (void)from;
  if (to == NmtState::operational) {
    keepalive_.start(now);
    return;
  }
  keepalive_.stop();
  deliver_all_zero(now);
}

void SimStimulatorNode::on_start_again(Nanos now) { keepalive_.start(now); }

void SimStimulatorNode::on_service(Nanos now) {
  const st::StimMode before = keepalive_.mode();
  const st::StimMode mode = keepalive_.update(now);
  if (mode == st::StimMode::normal || mode == st::StimMode::idle) return;
  if (before == st::StimMode::normal) held_ = baseline_received_ ? baseline_ : command_;
  const double share = keepalive_.hold_fraction(now);
  for (std::size_t i = 0; i < held_.size(); ++i) {
    st::ChannelSetting s = held_[i];
    // Whole microseconds, rounded down: the ramp never delivers more than the baseline.
    s.pw_us = static_cast<int>(std::floor(s.pw_us * share));
    if (s.pw_us != output_[i].pw_us || s.amplitude_da != output_[i].amplitude_da) deliver(i, s, now);
  }
}

void SimStimulatorNode::on_sync(Nanos now) {
  (void)now;
  if (!operational()) return;
  const int groups = st::groups_for(layout_.stim_channels);
  for (int g = 0; g < groups; ++g) {
    st::StatusFrame s;
    s.group = g;
    for (int k = 0; k < st::kChannelsPerFrame; ++k) {
      const std::size_t i = static_cast<std::size_t>(g * st::kChannelsPerFrame + k);
      if (i >= output_.size()) break;
      st::ChannelReadback& r = s.channel[static_cast<std::size_t>(k)];
      r.pw_us = output_[i].pw_us;
      r.amplitude_da = output_[i].amplitude_da;
      r.state = !has_muscle_[i] ? ChannelState::off : fault_[i];
    }
    send(st::encode_status(layout_, s));
  }
  st::StateFrame state;
  state.mode = keepalive_.mode();
  state.last_sequence = last_sequence_;
  state.baseline_received = baseline_received_;
  state.rejected = static_cast<int>(rejected() & 0xFF);
  send(st::encode_state(layout_, state));
}

void SimStimulatorNode::inject_channel_error(int channel, ChannelState state, Nanos now) {
  const std::size_t i = static_cast<std::size_t>(channel - 1);
  if (i >= fault_.size() || state == ChannelState::ok) return;
  fault_[i] = state;
  deliver(i, {}, now);
  co::Emergency e;
  e.node = node();
  e.code = state == ChannelState::electrode_error ? st::kEmcyElectrode : st::kEmcyOutput;
  e.error_register = co::error_register::generic |
                     (state == ChannelState::output_error ? co::error_register::current
                                                          : co::error_register::manufacturer);
  e.manufacturer[0] = static_cast<std::uint8_t>(channel);
  e.manufacturer[1] = static_cast<std::uint8_t>(state);
  send(co::encode_emcy(e));
}

void SimStimulatorNode::clear_channel_error(int channel, Nanos now) {
  const std::size_t i = static_cast<std::size_t>(channel - 1);
  if (i >= fault_.size() || fault_[i] == ChannelState::ok) return;
  fault_[i] = ChannelState::ok;
  deliver(i, command_[i], now);
  for (ChannelState s : fault_) {
    if (s != ChannelState::ok) return;  // another channel still in error
  }
  co::Emergency reset;
  reset.node = node();
  send(co::encode_emcy(reset));
}

SdoAbort SimStimulatorNode::sdo_read(SdoAddress a, std::uint32_t& value, std::uint8_t& size) {
  using namespace co::sdo_abort;
  switch (a.index) {
    case st::obj::channel_count:
      if (a.sub != 0) return no_sub_index;
      value = static_cast<std::uint32_t>(layout_.stim_channels);
      size = 1;
      return 0;
    case st::obj::pw_max:
      if (a.sub != 0) return no_sub_index;
      value = static_cast<std::uint32_t>(layout_.stim_pw_max_us);
      size = 1;
      return 0;
    case st::obj::keepalive: {
      const KeepAliveTimes& t = keepalive_.times();
      const Nanos v = a.sub == 1 ? t.hold : a.sub == 2 ? t.ramp : a.sub == 3 ? t.command_timeout : -1;
      if (v < 0) return no_sub_index;
      value = static_cast<std::uint32_t>(v / 1'000'000);
      size = 2;
      return 0;
    }
    case st::obj::consumer_heartbeat:
      if (a.sub != 1) return no_sub_index;
      value = (static_cast<std::uint32_t>(layout_.controller) << 16) |
              static_cast<std::uint32_t>(keepalive_.times().heartbeat_timeout / 1'000'000);
      size = 4;
      return 0;
    case 0x1017:
      if (a.sub != 0) return no_sub_index;
      value = producer_heartbeat_ms_;
      size = 2;
      return 0;
    default: return no_object;
  }
}

SdoAbort SimStimulatorNode::sdo_write(SdoAddress a, std::uint32_t value, std::uint8_t size) {
  using namespace co::sdo_abort;
  switch (a.index) {
    case st::obj::channel_count:
    case st::obj::pw_max:
    case 0x1017: return read_only;
    case st::obj::keepalive: {
      if (a.sub < 1 || a.sub > 3) return no_sub_index;
      if (size != 2) return length_mismatch;
      // A hold of 0 is allowed (ramp at once); a ramp or timeout of 0 is not.
      if (value == 0 && a.sub != 1) return value_too_low;
      if (value > 60'000) return value_too_high;
      KeepAliveTimes& t = keepalive_.times();
      (a.sub == 1 ? t.hold : a.sub == 2 ? t.ramp : t.command_timeout) = from_ms(value);
      return 0;
    }
    case st::obj::consumer_heartbeat: {
      if (a.sub != 1) return no_sub_index;
      if (size != 4) return length_mismatch;
      const std::uint32_t producer = (value >> 16) & 0xFF;
      const std::uint32_t ms = value & 0xFFFF;
      if (producer != layout_.controller) return invalid_value;
      if (ms == 0) return value_too_low;
      keepalive_.times().heartbeat_timeout = from_ms(ms);
      return 0;
    }
    default: return no_object;
  }
}

}  // namespace stance::sim::can_devices
