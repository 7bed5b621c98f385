#include "drivers/socketcan/node_link.hpp"

namespace stance::can {

NodeLink::NodeLink(CanMaster& master, canopen::NodeId node, std::string what)
    : master_(master),
      node_(node),
      what_(std::move(what) + " (node " + hex(node) + ")"),
      consumer_(node, master.layout().heartbeat_timeout) {
  master_.endpoint().on(canopen::cob::heartbeat + node, [this](const CanFrame& f) {
    const Decoded<canopen::Heartbeat> h = canopen::decode_heartbeat(f);
    if (!h) {
      master_.endpoint().reject(f, h.error);
      return;
    }
    consumer_.on_heartbeat(f.timestamp, h->state);
  });
  master_.endpoint().on(canopen::cob::emcy + node, [this](const CanFrame& f) {
    const Decoded<canopen::Emergency> e = canopen::decode_emcy(f);
    if (!e) {
      master_.endpoint().reject(f, e.error);
      return;
    }
    if (e->is_reset()) {
      emcy_.reset();
    } else {
      emcy_ = *e;
      ++emcy_count_;
    }
    if (emcy_hook_) emcy_hook_(*e);
  });
}

bool NodeLink::await_alive(Nanos timeout, std::string& error) {
  if (master_.await([this] { return consumer_.seen(); }, timeout)) return true;
  error = what_ + ": no heartbeat within " + std::to_string(timeout / 1'000'000) +
          " ms (is the device powered and on this bus?)";
  return false;
}

bool NodeLink::start(Nanos timeout, std::string& error) {
  if (IoStatus s = master_.send_nmt(canopen::NmtCommand::start, node_); !s) {
    error = what_ + ": NMT start not sent: " + s.error;
    return false;
  }
  const Nanos sent = master_.now();
  const bool up = master_.await(
      [&] {
        return consumer_.last_seen() && *consumer_.last_seen() >= sent &&
               consumer_.state() == canopen::NmtState::operational;
      },
      timeout);
  if (!up) {
    error = what_ + ": not operational within " + std::to_string(timeout / 1'000'000) +
            " ms of NMT start (last state: " + std::string(to_string(consumer_.state())) + ")";
    return false;
  }
  consumer_.arm(master_.now());
  started_ = true;
  return true;
}

void NodeLink::stop() {
  master_.send_nmt(canopen::NmtCommand::enter_pre_operational, node_);
  started_ = false;
}

std::string NodeLink::problem() const {
  std::string link = link_problem();
  return link.empty() ? state_problem() : link;
}

std::string NodeLink::link_problem() const {
  if (std::string b = bus_state_problem(master_); !b.empty() && master_.bus_state() == BusState::bus_off) {
    return what_ + ": " + b;
  }
  const Nanos now = master_.now();
  if (consumer_.lost(now)) {
    return what_ + ": heartbeat lost (silent for " + std::to_string(consumer_.silence(now) / 1'000'000) +
           " ms, timeout " + std::to_string(consumer_.timeout() / 1'000'000) + " ms)";
  }
  return {};
}

std::string NodeLink::state_problem() const {
  // A lost heartbeat leaves the last state it reported: that is the link's problem, not this.
  if (consumer_.lost(master_.now())) return {};
  if (started_ && consumer_.state() != canopen::NmtState::operational) {
    return what_ + ": no longer operational (" + std::string(to_string(consumer_.state())) + ")";
  }
  return {};
}

std::string NodeLink::emergency_text() const {
  if (!emcy_) return {};
  return what_ + ": EMCY " + hex(emcy_->code, 4) + " " + canopen::describe_emcy_code(emcy_->code);
}

}  // namespace stance::can
