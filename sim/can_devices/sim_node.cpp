#include "sim/can_devices/sim_node.hpp"

namespace stance::sim::can_devices {

namespace co = can::canopen;

SimNode::SimNode(can::CanEndpoint& endpoint, NodeId node, Nanos heartbeat_period, std::string name)
    : endpoint_(endpoint), node_(node), name_(std::move(name)), heartbeat_(heartbeat_period) {
  endpoint_.on(co::cob::nmt, [this](const can::CanFrame& f) { on_nmt(f); });
}

void SimNode::serve_sdo() {
  endpoint_.on(co::cob::sdo_rx + node_, [this](const can::CanFrame& f) { on_sdo(f); });
}

void SimNode::power_on(Nanos now) {
  powered_ = true;
  state_ = NmtState::boot_up;
  send(co::encode_heartbeat(node_, NmtState::boot_up));
  enter(NmtState::pre_operational, now);
}

void SimNode::enter(NmtState s, Nanos now) {
  const NmtState from = state_;
  state_ = s;
  heartbeat_.announce();
  if (from != s) on_state_change(from, s, now);
}

void SimNode::service(Nanos now) {
  if (!powered_) return;
  if (heartbeat_on_ && heartbeat_.due(now)) {
    send(co::encode_heartbeat(node_, state_));
    heartbeat_.sent(now);
  }
  on_service(now);
}

can::IoStatus SimNode::send(const can::CanFrame& f) {
  if (silent_) return {};
  return endpoint_.send(f);
}

void SimNode::reject(const can::CanFrame& f, std::string_view reason) {
  ++rejected_;
  endpoint_.reject(f, name_ + ": " + std::string(reason));
}

void SimNode::on_nmt(const can::CanFrame& f) {
  const can::Decoded<co::NmtMessage> m = co::decode_nmt(f);
  if (!m) {
    reject(f, m.error);
    return;
  }
  if (!powered_ || !m->addresses(node_)) return;
  const Nanos now = f.timestamp;
  switch (m->command) {
    case co::NmtCommand::start:
      if (state_ == NmtState::operational) {
        on_start_again(now);
      } else {
        enter(NmtState::operational, now);
      }
      break;
    case co::NmtCommand::stop: enter(NmtState::stopped, now); break;
    case co::NmtCommand::enter_pre_operational: enter(NmtState::pre_operational, now); break;
    case co::NmtCommand::reset_node:
    case co::NmtCommand::reset_communication:
      enter(NmtState::boot_up, now);
      send(co::encode_heartbeat(node_, NmtState::boot_up));
      enter(NmtState::pre_operational, now);
      break;
  }
}

void SimNode::on_sdo(const can::CanFrame& f) {
  const can::Decoded<co::SdoRequest> r = co::decode_sdo_request(f, node_);
  if (!r) {
    reject(f, r.error);
    // A full-length request we cannot serve gets the CiA 301 answer; anything shorter has no
    // address to answer to.
    if (f.len == 8 && !f.extended && !f.fd) {
      send(co::encode_sdo_abort(node_, {can::get_u16(f, 1), f.data[3]}, co::sdo_abort::bad_command,
                                false));
    }
    return;
  }
  if (state_ == NmtState::stopped || !powered_) return;  // CiA 301: no SDO while stopped
  const SdoAddress a = r->address;
  switch (r->kind) {
    case co::SdoRequest::Kind::abort: return;  // the client gave up: nothing to answer
    case co::SdoRequest::Kind::upload: {
      std::uint32_t value = 0;
      std::uint8_t size = 4;
      if (const SdoAbort code = sdo_read(a, value, size); code != 0) {
        send(co::encode_sdo_abort(node_, a, code, false));
      } else {
        send(co::encode_sdo_upload_data(node_, a, value, size));
      }
      return;
    }
    case co::SdoRequest::Kind::download:
      if (const SdoAbort code = sdo_write(a, r->value, r->size); code != 0) {
        send(co::encode_sdo_abort(node_, a, code, false));
      } else {
        send(co::encode_sdo_download_done(node_, a));
      }
      return;
  }
}

}  // namespace stance::sim::can_devices
