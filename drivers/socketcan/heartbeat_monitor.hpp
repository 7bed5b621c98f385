#pragma once
// Heartbeat producer and consumer (CiA 301 §7.2.8.3.2.1) as pure functions of time: the
// producer says when its next heartbeat is due, the consumer whether a node's heartbeat has
// been missing for longer than its consumer time. Neither reads a clock.
#include <optional>

#include "drivers/socketcan/canopen.hpp"

namespace stance::can::canopen {

class HeartbeatProducer {
 public:
  explicit HeartbeatProducer(Nanos period);
  // True when a heartbeat should go out at `now` (the first one is due at once).
  bool due(Nanos now) const { return !last_ || now - *last_ >= period_; }
  void sent(Nanos now) { last_ = now; }
  // Makes the next due() true at once: a state change is announced immediately.
  void announce() { last_.reset(); }
  Nanos period() const { return period_; }

 private:
  Nanos period_;
  std::optional<Nanos> last_;
};

class HeartbeatConsumer {
 public:
  // `timeout`: the consumer heartbeat time (object 0x1016), > the producer's period.
  HeartbeatConsumer(NodeId node, Nanos timeout);

  void on_heartbeat(Nanos t, NmtState state);
  // Starts the timeout from `t` without a heartbeat (when monitoring begins): a node that
  // never speaks is lost one timeout later.
  void arm(Nanos t);

  // Lost: armed or seen, and nothing for longer than the timeout.
  bool lost(Nanos now) const;
  bool seen() const { return last_seen_.has_value(); }
  std::optional<Nanos> last_seen() const { return last_seen_; }
  NmtState state() const { return state_; }
  NodeId node() const { return node_; }
  Nanos timeout() const { return timeout_; }
  // Age of the last heartbeat (or of arming), for messages.
  Nanos silence(Nanos now) const;

 private:
  NodeId node_;
  Nanos timeout_;
  std::optional<Nanos> last_seen_;
  std::optional<Nanos> armed_at_;
  NmtState state_ = NmtState::boot_up;
};

}  // namespace stance::can::canopen
