#pragma once
// Several CAN endpoints in one process, for unit tests and lock-step sessions: a frame sent on
// one endpoint is delivered, stamped with the network's clock, to every other endpoint whose
// filters it passes (like sockets on one interface: no echo to the sender). Error frames can
// be injected to every endpoint, as a CAN controller reports them to all its sockets.
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "drivers/socketcan/can_bus.hpp"

namespace stance::can {

class InProcessBus;

class InProcessNetwork {
 public:
  // `clock` gives the time stamped on every delivered frame and returned by now().
  explicit InProcessNetwork(std::function<Nanos()> clock, bool fd_capable = true);
  InProcessNetwork(const InProcessNetwork&) = delete;
  InProcessNetwork& operator=(const InProcessNetwork&) = delete;
  ~InProcessNetwork();

  // A new endpoint; the network must outlive it. `rx_capacity` frames are queued before
  // further frames to this endpoint are dropped (and counted), as a socket buffer would.
  std::unique_ptr<InProcessBus> open(std::string name, std::size_t rx_capacity = 8192);

  // Delivers an error frame (CAN_ERR_* class bits in f.id) to every endpoint.
  void inject_error_frame(const CanFrame& f);

  // Called when an endpoint waits with nothing to receive, with the time it would wait: a
  // lock-step harness runs the other nodes (and may advance the clock) here.
  void set_idle_hook(std::function<void(Nanos)> hook) { idle_hook_ = std::move(hook); }
  // Every frame carried, as candump would print it (for protocol checks in tests).
  void set_tap(std::function<void(const CanFrame&)> tap) { tap_ = std::move(tap); }

  Nanos now() const { return clock_(); }
  bool fd_capable() const { return fd_; }
  std::uint64_t frames_carried() const { return carried_; }

 private:
  friend class InProcessBus;
  void deliver(const InProcessBus* from, CanFrame f);
  void detach(const InProcessBus* endpoint);
  void idle(Nanos timeout);

  std::function<Nanos()> clock_;
  bool fd_;
  std::vector<InProcessBus*> endpoints_;
  std::function<void(Nanos)> idle_hook_;
  std::function<void(const CanFrame&)> tap_;
  std::uint64_t carried_ = 0;
  bool in_idle_hook_ = false;
};

class InProcessBus final : public CanBus {
 public:
  ~InProcessBus() override;

  bool wait_readable(Nanos timeout) override;
  IoStatus set_filters(const std::vector<CanFilter>& filters) override;
  Nanos now() const override;
  std::string_view name() const override { return name_; }
  bool fd_capable() const override;

  std::size_t pending() const { return rx_.size(); }
  std::uint64_t rx_dropped() const { return dropped_; }
  // Fault injection: while set, every send fails with this reason (a dead transceiver).
  void fail_sends(std::string reason) { send_failure_ = std::move(reason); }

 protected:
  IoStatus do_send(const CanFrame& f) override;
  std::optional<CanFrame> do_receive() override;

 private:
  friend class InProcessNetwork;
  InProcessBus(InProcessNetwork& network, std::string name, std::size_t capacity);
  void accept(const CanFrame& f);

  InProcessNetwork* network_;  // null once the network is gone
  std::string name_;
  std::size_t capacity_;
  std::deque<CanFrame> rx_;
  std::vector<CanFilter> filters_;
  std::uint64_t dropped_ = 0;
  std::string send_failure_;
};

// A clock a test or a lock-step session sets by hand.
class ManualClock {
 public:
  Nanos now() const { return now_; }
  void set(Nanos t) { now_ = t; }
  void advance(Nanos dt) { now_ += dt; }
  std::function<Nanos()> function() const {
    return [this] { return now_; };
  }

 private:
  Nanos now_ = 0;
};

}  // namespace stance::can
