#include "drivers/socketcan/in_process_bus.hpp"

#include <algorithm>
#include <stdexcept>

namespace stance::can {

InProcessNetwork::InProcessNetwork(std::function<Nanos()> clock, bool fd_capable)
    : clock_(std::move(clock)), fd_(fd_capable) {
  if (!clock_) throw std::invalid_argument("InProcessNetwork: a clock is required");
}

InProcessNetwork::~InProcessNetwork() {
  // An endpoint left open is cut off: it can no longer send or reach the network.
  for (InProcessBus* e : endpoints_) e->network_ = nullptr;
}

std::unique_ptr<InProcessBus> InProcessNetwork::open(std::string name, std::size_t rx_capacity) {
  if (rx_capacity == 0) throw std::invalid_argument("InProcessNetwork: rx capacity must be > 0");
  std::unique_ptr<InProcessBus> bus(new InProcessBus(*this, std::move(name), rx_capacity));
  endpoints_.push_back(bus.get());
  return bus;
}

void InProcessNetwork::inject_error_frame(const CanFrame& f) {
  CanFrame e = f;
  e.error = true;
  e.len = 8;
  deliver(nullptr, e);
}

void InProcessNetwork::deliver(const InProcessBus* from, CanFrame f) {
  f.timestamp = clock_();
  ++carried_;
  if (tap_) tap_(f);
  for (InProcessBus* e : endpoints_) {
    if (e != from) e->accept(f);
  }
}

void InProcessNetwork::detach(const InProcessBus* endpoint) {
  endpoints_.erase(std::remove(endpoints_.begin(), endpoints_.end(), endpoint), endpoints_.end());
}

void InProcessNetwork::idle(Nanos timeout) {
  // A hook that waits on a bus itself must not recurse into the hook.
  if (!idle_hook_ || in_idle_hook_) return;
  in_idle_hook_ = true;
  idle_hook_(timeout);
  in_idle_hook_ = false;
}

InProcessBus::InProcessBus(InProcessNetwork& network, std::string name, std::size_t capacity)
    : network_(&network), name_(std::move(name)), capacity_(capacity) {}

InProcessBus::~InProcessBus() {
  if (network_ != nullptr) network_->detach(this);
}

Nanos InProcessBus::now() const { return network_ != nullptr ? network_->now() : 0; }

bool InProcessBus::fd_capable() const { return network_ != nullptr && network_->fd_capable(); }

bool InProcessBus::wait_readable(Nanos timeout) {
  if (rx_.empty() && network_ != nullptr) network_->idle(timeout);
  return !rx_.empty();
}

IoStatus InProcessBus::set_filters(const std::vector<CanFilter>& filters) {
  filters_ = filters;
  return {};
}

IoStatus InProcessBus::do_send(const CanFrame& f) {
  if (!send_failure_.empty()) return IoStatus::failure(name_ + ": not sent: " + send_failure_);
  if (network_ == nullptr) return IoStatus::failure(name_ + ": not sent: network is gone");
  network_->deliver(this, f);
  return {};
}

std::optional<CanFrame> InProcessBus::do_receive() {
  if (rx_.empty()) return std::nullopt;
  CanFrame f = rx_.front();
  rx_.pop_front();
  return f;
}

void InProcessBus::accept(const CanFrame& f) {
  if (!f.error && !filters_.empty() &&
      std::none_of(filters_.begin(), filters_.end(),
                   [&f](const CanFilter& flt) { return flt.matches(f); })) {
    return;
  }
  if (rx_.size() >= capacity_) {
    ++dropped_;
    return;
  }
  rx_.push_back(f);
}

}  // namespace stance::can
