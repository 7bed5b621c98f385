#pragma once
// The controller's node on the bus (node NetworkLayout::controller): NMT master, SYNC producer
// at the start of every control tick, heartbeat producer (the stimulator's keep-alive), and
// the controller-state PDO. The CAN drivers share it and call service() from every read() and
// write(), so the heartbeat comes from the control thread: if that thread stalls, the
// stimulator notices.
#include <functional>
#include <optional>

#include "drivers/socketcan/can_endpoint.hpp"
#include "drivers/socketcan/controller_state.hpp"
#include "drivers/socketcan/heartbeat_monitor.hpp"
#include "drivers/socketcan/network_layout.hpp"

namespace stance::can {

class CanMaster {
 public:
  CanMaster(CanBus& bus, const NetworkLayout& layout);
  CanMaster(const CanMaster&) = delete;
  CanMaster& operator=(const CanMaster&) = delete;

  // Receives and dispatches pending frames; sends the controller heartbeat when due.
  void service();
  // Start of a control tick: SYNC (counter 1..240), then service().
  IoStatus send_sync();
  // The controller-state PDO, when it changed or its period has passed.
  void publish_state(const ControllerState& s);
  IoStatus send_nmt(canopen::NmtCommand c, canopen::NodeId node);
  // Like CanEndpoint::await, servicing the heartbeat while waiting.
  bool await(const std::function<bool()>& done, Nanos timeout);

  // Fault injection: a controller whose heartbeat stops (the control thread keeps running).
  void set_heartbeat_enabled(bool on) { heartbeat_on_ = on; }

  CanEndpoint& endpoint() { return endpoint_; }
  const CanEndpoint& endpoint() const { return endpoint_; }
  const NetworkLayout& layout() const { return layout_; }
  Nanos now() const { return endpoint_.now(); }
  BusState bus_state() const { return endpoint_.bus().state(); }
  std::uint8_t sync_counter() const { return sync_counter_; }
  std::uint64_t syncs_sent() const { return syncs_; }

 private:
  CanEndpoint endpoint_;
  NetworkLayout layout_;
  canopen::HeartbeatProducer heartbeat_;
  bool heartbeat_on_ = true;
  std::uint8_t sync_counter_ = 0;
  std::uint64_t syncs_ = 0;
  std::optional<ControllerState> last_state_;
  Nanos last_state_sent_ = 0;
};

// "CAN bus-off" / "CAN error-passive" for driver messages; empty while ok.
std::string bus_state_problem(const CanMaster& m);

}  // namespace stance::can
