#include "drivers/socketcan/heartbeat_monitor.hpp"

#include <stdexcept>

namespace stance::can::canopen {

HeartbeatProducer::HeartbeatProducer(Nanos period) : period_(period) {
  if (period <= 0) throw std::invalid_argument("heartbeat producer: period must be positive");
}

HeartbeatConsumer::HeartbeatConsumer(NodeId node, Nanos timeout) : node_(node), timeout_(timeout) {
  if (!valid_node(node)) throw std::invalid_argument("heartbeat consumer: node id must be 1-127");
  if (timeout <= 0) throw std::invalid_argument("heartbeat consumer: timeout must be positive");
}

void HeartbeatConsumer::on_heartbeat(Nanos t, NmtState state) {
  last_seen_ = t;
  state_ = state;
}

void HeartbeatConsumer::arm(Nanos t) {
  if (!armed_at_) armed_at_ = t;
}

Nanos HeartbeatConsumer::silence(Nanos now) const {
  if (last_seen_) return now - *last_seen_;
  if (armed_at_) return now - *armed_at_;
  return 0;
}

bool HeartbeatConsumer::lost(Nanos now) const {
  if (!last_seen_ && !armed_at_) return false;
  return silence(now) > timeout_;
}

}  // namespace stance::can::canopen
