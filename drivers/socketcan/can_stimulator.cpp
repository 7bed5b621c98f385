#include "drivers/socketcan/can_stimulator.hpp"

#include <string>

namespace stance::can {

namespace {
constexpr Nanos kAliveTimeout = from_seconds(1.0);
constexpr Nanos kBaselineRefresh = from_seconds(1.0);
}  // namespace

CanStimulator::CanStimulator(CanMaster& master, const config::Profile& profile)
    : master_(master),
      profile_(profile),
      layout_(master.layout()),
      link_(master, master.layout().stimulator, "stimulator"),
      sdo_(master, master.layout().stimulator),
      pending_(static_cast<std::size_t>(master.layout().stim_channels)),
      readback_(static_cast<std::size_t>(master.layout().stim_channels)) {
  master_.endpoint().on(canopen::cob::tpdo1 + layout_.stimulator, [this](const CanFrame& f) {
    const Decoded<stim::StatusFrame> s = stim::decode_status(layout_, f);
    if (!s) {
      master_.endpoint().reject(f, s.error);
      return;
    }
    for (int k = 0; k < stim::kChannelsPerFrame; ++k) {
      const int index = s->first_channel() - 1 + k;
      if (index >= layout_.stim_channels) break;
      pending_[static_cast<std::size_t>(index)] = s->channel[static_cast<std::size_t>(k)];
    }
    pending_groups_ |= 1u << s->group;
  });
  master_.endpoint().on(canopen::cob::tpdo2 + layout_.stimulator, [this](const CanFrame& f) {
    const Decoded<stim::StateFrame> s = stim::decode_state(layout_, f);
    if (!s) {
      master_.endpoint().reject(f, s.error);
      return;
    }
    state_ = *s;
    state_seen_ = true;
    state_at_ = f.timestamp;
    const std::uint32_t all = (1u << stim::groups_for(layout_.stim_channels)) - 1u;
    if ((pending_groups_ & all) == all) {
      readback_ = pending_;
      readback_at_ = f.timestamp;
      readback_sequence_ = s->last_sequence;
    } else if (pending_groups_ != 0) {
      ++incomplete_status_sets_;  // a status frame lost: this SYNC's readback is not used
    }
    pending_groups_ = 0;
  });
}

drivers::IoResult CanStimulator::on_configure() {
  std::string error;
  if (!link_.await_alive(kAliveTimeout, error)) {
    set_error(error);
    return drivers::IoResult::error;
  }
  std::uint32_t channels = 0, pw_max = 0;
  if (!sdo_.read(stim::obj::channel_count, 0, channels, "read channel count", error) ||
      !sdo_.read(stim::obj::pw_max, 0, pw_max, "read PW maximum", error)) {
    set_error(std::string(device_name()) + ": " + error);
    return drivers::IoResult::error;
  }
  if (static_cast<int>(channels) < layout_.stim_channels) {
    set_error(std::string(device_name()) + ": the stimulator has " + std::to_string(channels) +
              " channels; the profile uses channel " + std::to_string(layout_.stim_channels));
    return drivers::IoResult::error;
  }
  if (static_cast<int>(pw_max) < layout_.stim_pw_max_us) {
    set_error(std::string(device_name()) + ": the stimulator's PW maximum is " +
              std::to_string(pw_max) + " us, below the site's hardware limit of " +
              std::to_string(layout_.stim_pw_max_us) + " us: fix limits.toml");
    return drivers::IoResult::error;
  }
  const auto ms = [](Nanos t) { return static_cast<std::uint32_t>(t / 1'000'000); };
  const std::uint32_t consumer = (static_cast<std::uint32_t>(layout_.controller) << 16) |
                                 ms(layout_.heartbeat_timeout);
  if (!sdo_.write(stim::obj::keepalive, 1, ms(layout_.keepalive_hold), 2, "set keep-alive hold", error) ||
      !sdo_.write(stim::obj::keepalive, 2, ms(layout_.keepalive_ramp), 2, "set keep-alive ramp", error) ||
      !sdo_.write(stim::obj::keepalive, 3, ms(layout_.command_timeout), 2, "set command timeout", error) ||
      !sdo_.write(stim::obj::consumer_heartbeat, 1, consumer, 4, "set controller heartbeat", error)) {
    set_error(std::string(device_name()) + ": " + error);
    return drivers::IoResult::error;
  }
  return drivers::IoResult::ok;
}

drivers::IoResult CanStimulator::on_activate() {
  std::string error;
  pending_groups_ = 0;  // a set begun before the start is not this activation's
  if (!link_.start(kAliveTimeout, error)) {
    set_error(error);
    return drivers::IoResult::error;
  }
  state_seen_ = false;  // only what the stimulator says once started counts
  written_since_start_ = false;
  last_written_.clear();
  takeover_sent_at_ = -1;
  active_since_ = master_.now();
  return drivers::IoResult::ok;
}

drivers::IoResult CanStimulator::on_deactivate() {
  std::string error;
  const bool zeroed = send_all(std::vector<stim::ChannelSetting>(readback_.size()), sequence_++, false, error);
  link_.stop();
  if (!zeroed) {
    set_error(error);
    return drivers::IoResult::error;
  }
  return drivers::IoResult::ok;
}

bool CanStimulator::settings_of(const safety::SafeStimCommand& c,
                                std::vector<stim::ChannelSetting>& out, std::string& error) const {
  out.assign(static_cast<std::size_t>(layout_.stim_channels), stim::ChannelSetting{});
  for (const safety::ChannelCommand& ch : c.channels()) {
    if (ch.channel < 1 || ch.channel > layout_.stim_channels) {
      error = std::string(device_name()) + ": write refused: channel " + std::to_string(ch.channel) +
              " is not one of the stimulator's 1-" + std::to_string(layout_.stim_channels);
      return false;
    }
    if (ch.pw_us < 0 || ch.pw_us > layout_.stim_pw_max_us) {
      error = std::string(device_name()) + ": write refused: channel " + std::to_string(ch.channel) +
              " PW " + std::to_string(ch.pw_us) + " us outside 0-" +
              std::to_string(layout_.stim_pw_max_us) + " us";
      return false;
    }
    out[static_cast<std::size_t>(ch.channel - 1)] = {ch.pw_us, stim::amplitude_to_da(ch.amplitude_ma)};
  }
  return true;
}

bool CanStimulator::send_all(const std::vector<stim::ChannelSetting>& s, int sequence,
                             bool baseline, std::string& error) {
  for (const CanFrame& f : stim::encode_all_groups(layout_, s, sequence, baseline)) {
    if (IoStatus st = master_.endpoint().send(f); !st) {
      error = std::string(device_name()) + ": " + st.error;
      return false;
    }
    ++frames_sent_;
  }
  return true;
}

drivers::IoResult CanStimulator::do_write(const safety::SafeStimCommand& command) {
  master_.service();
  std::vector<stim::ChannelSetting> settings;
  std::string error;
  const bool sent = settings_of(command, settings, error) && send_all(settings, sequence_, false, error);
  // Every write takes a sequence number, sent or not: the safety monitor notes every write,
  // and the echoed sequence must count back through the same history (readback_age).
  sequence_ = (sequence_ + 1) & 0x0F;
  written_since_start_ = true;
  if (!sent) {
    last_written_.clear();  // part of it may have gone out: nothing is known to be sent whole
    set_error(error);
    return drivers::IoResult::error;
  }
  last_written_ = std::move(settings);
  return drivers::IoResult::ok;
}

drivers::IoResult CanStimulator::write_keepalive_baseline(const safety::SafeStimCommand& baseline) {
  if (!require_active("write_keepalive_baseline")) return drivers::IoResult::error;
  std::vector<stim::ChannelSetting> settings;
  std::string error;
  if (!settings_of(baseline, settings, error)) {
    set_error(error);
    return drivers::IoResult::error;
  }
  const Nanos t = master_.now();
  const bool changed =
      !baseline_sent_ || settings.size() != last_baseline_.size() ||
      [&] {
        for (std::size_t i = 0; i < settings.size(); ++i) {
          if (settings[i].pw_us != last_baseline_[i].pw_us ||
              settings[i].amplitude_da != last_baseline_[i].amplitude_da) {
            return true;
          }
        }
        return false;
      }();
  const Nanos since = t - baseline_sent_at_;
  if (baseline_sent_ && !(changed && since >= layout_.baseline_period) && since < kBaselineRefresh) {
    return drivers::IoResult::ok;
  }
  if (!send_all(settings, sequence_, true, error)) {
    set_error(error);
    return drivers::IoResult::error;
  }
  last_baseline_ = std::move(settings);
  baseline_sent_at_ = t;
  baseline_sent_ = true;
  return drivers::IoResult::ok;
}

namespace {
void append(std::string& why, const std::string& s) {
  if (s.empty()) return;
  if (!why.empty()) why += "; ";
  why += s;
}
}  // namespace

std::string CanStimulator::link_problem() const {
  std::string why = link_.link_problem();
  const Nanos t = master_.now();
  // State PDOs follow SYNC, which starts with the first control tick after activation.
  const Nanos last = state_seen_ ? state_at_ : active_since_;
  if (t - last > layout_.heartbeat_timeout) {
    append(why, "stimulator state PDO not received for " + std::to_string((t - last) / 1'000'000) + " ms");
  }
  return why;
}

std::string CanStimulator::device_problem() const {
  std::string why = link_.state_problem();
  if (link_.active_emergency()) append(why, link_.emergency_text());
  const Nanos t = master_.now();
  const Nanos last = state_seen_ ? state_at_ : active_since_;
  if (t - last <= layout_.heartbeat_timeout && state_seen_ && state_.mode != stim::StimMode::normal &&
      state_.mode != stim::StimMode::keepalive_hold) {
    append(why, "stimulator in " + std::string(stim::to_string(state_.mode)) +
                    " (its keep-alive tripped: the controller was silent)");
  }
  return why;
}

bool CanStimulator::holding_keepalive_baseline() const {
  return state_seen_ && state_.mode == stim::StimMode::keepalive_hold &&
         master_.now() - state_at_ <= layout_.heartbeat_timeout;
}

std::string CanStimulator::take_over_from_keepalive_hold() {
  const std::string held = "stimulator holding its keep-alive baseline (its keep-alive tripped: "
                           "the controller was silent)";
  if (readback_at_ != state_at_) return held + "; not taken over before a complete status set";
  if (last_written_.size() != readback_.size()) {
    return held + "; not taken over before a command has been sent whole";
  }
  for (std::size_t i = 0; i < readback_.size(); ++i) {
    const stim::ChannelReadback& r = readback_[i];
    const stim::ChannelSetting& w = last_written_[i];
    if (r.pw_us != w.pw_us || r.amplitude_da != w.amplitude_da) {
      return held + "; not taken over while channel " + std::to_string(i + 1) + " holds " +
             std::to_string(r.pw_us) + " us " + std::to_string(r.amplitude_da) +
             " dA and the newest command is " + std::to_string(w.pw_us) + " us " +
             std::to_string(w.amplitude_da) + " dA";
    }
  }
  // One NMT start per state PDO that still says hold: a second is harmless, none is not.
  if (takeover_sent_at_ >= state_at_) return held + "; NMT start sent, waiting for it to take";
  if (IoStatus st = master_.send_nmt(canopen::NmtCommand::start, layout_.stimulator); !st) {
    return held + "; NMT start to take it over could not be sent: " + st.error;
  }
  takeover_sent_at_ = master_.now();
  ++keepalive_takeovers_;
  return held + "; its output equals the newest command: NMT start sent to take it over";
}

drivers::IoResult CanStimulator::do_read(StimulatorStatus& status) {
  master_.service();
  status.channels.clear();
  status.channels.reserve(profile_.muscles.size());
  for (const config::Muscle& m : profile_.muscles) {
    const std::size_t i = static_cast<std::size_t>(m.channel - 1);
    const stim::ChannelReadback& r = readback_[i];
    ChannelStatus c;
    c.channel = m.channel;
    c.applied_pw_us = r.pw_us;
    c.applied_amplitude_ma = stim::da_to_ma(r.amplitude_da);
    c.state = r.state;
    status.channels.push_back(c);
  }
  const bool have_readback = readback_at_ >= 0;
  status.stamp = have_readback ? readback_at_ : 0;
  // TPDO2 echoes the sequence of the last command the stimulator accepted: how many writes
  // back that is (mod 16), so the readback check compares with the command it reflects.
  status.readback_age = have_readback && written_since_start_
                            ? ((sequence_ - 1 - readback_sequence_) & 0x0F)
                            : -1;
  status.link_lost_reason = link_problem();
  status.self_holding = false;
  if (status.link_lost_reason.empty() && holding_keepalive_baseline()) {
    status.self_holding = true;
    status.link_lost_reason = take_over_from_keepalive_hold();
  }
  if (state_seen_ && (state_.mode == stim::StimMode::keepalive_ramp ||
                      state_.mode == stim::StimMode::keepalive_off)) {
    status.self_holding = true;
  }
  status.link_lost = !status.link_lost_reason.empty();
  status.device_error_reason = device_problem();
  status.device_error = !status.device_error_reason.empty();
  std::string why = status.link_lost_reason;
  append(why, status.device_error_reason);
  if (!why.empty()) {
    set_error(std::string(device_name()) + ": " + why);
    return drivers::IoResult::error;
  }
  return drivers::IoResult::ok;
}

}  // namespace stance::can
