#pragma once
// The controller's view of one remote node: its heartbeat (consumer, with the layout's
// timeout), its NMT state, and its emergencies. Every CAN driver holds one per device node and
// asks it whether the node can still be trusted.
#include <functional>
#include <optional>
#include <string>

#include "drivers/socketcan/can_master.hpp"
#include "drivers/socketcan/canopen_emcy.hpp"
#include "drivers/socketcan/heartbeat_monitor.hpp"

namespace stance::can {

class NodeLink {
 public:
  // `what` names the device in messages ("stimulator").
  NodeLink(CanMaster& master, canopen::NodeId node, std::string what);
  NodeLink(const NodeLink&) = delete;
  NodeLink& operator=(const NodeLink&) = delete;

  // Waits for any heartbeat (boot-up, pre-operational...) of the node.
  bool await_alive(Nanos timeout, std::string& error);
  // NMT start, then waits for an operational heartbeat; arms the consumer.
  bool start(Nanos timeout, std::string& error);
  // NMT enter pre-operational (outputs of a stance device go to their safe state).
  void stop();

  // Empty while the node is trusted; else why not: link_problem(), else state_problem().
  std::string problem() const;
  // The link to the node: this controller bus-off, or the node's heartbeat lost.
  std::string link_problem() const;
  // The node itself: no longer operational once started (it reset or was stopped).
  std::string state_problem() const;
  bool lost() const { return consumer_.lost(master_.now()); }
  const canopen::HeartbeatConsumer& heartbeat() const { return consumer_; }
  // The last emergency that was not followed by an error reset.
  const std::optional<canopen::Emergency>& active_emergency() const { return emcy_; }
  std::string emergency_text() const;
  std::uint64_t emergencies() const { return emcy_count_; }
  void on_emergency(std::function<void(const canopen::Emergency&)> f) { emcy_hook_ = std::move(f); }

  canopen::NodeId node() const { return node_; }
  const std::string& what() const { return what_; }

 private:
  CanMaster& master_;
  canopen::NodeId node_;
  std::string what_;
  canopen::HeartbeatConsumer consumer_;
  bool started_ = false;
  std::optional<canopen::Emergency> emcy_;
  std::uint64_t emcy_count_ = 0;
  std::function<void(const canopen::Emergency&)> emcy_hook_;
};

}  // namespace stance::can
