#pragma once
// What every simulated CANopen device does the same way: NMT slave (boot-up heartbeat at
// power-on, then pre-operational; start / stop / pre-operational / resets from the master),
// heartbeat producer (also sent at once on every NMT state change, so a master waiting for
// "operational" hears it without a period's delay), an expedited SDO server over the device's
// object dictionary, and the fault switches the tests and stance-devsim use (heartbeat off,
// node silent).
#include <cstdint>
#include <string>

#include "drivers/socketcan/can_endpoint.hpp"
#include "drivers/socketcan/canopen_sdo.hpp"
#include "drivers/socketcan/heartbeat_monitor.hpp"

namespace stance::sim::can_devices {

using can::canopen::NmtState;
using can::canopen::NodeId;
using can::canopen::SdoAddress;

// What an object-dictionary access returns: 0 (done) or a CiA 301 abort code.
using SdoAbort = std::uint32_t;

class SimNode {
 public:
  SimNode(can::CanEndpoint& endpoint, NodeId node, Nanos heartbeat_period, std::string name);
  SimNode(const SimNode&) = delete;
  SimNode& operator=(const SimNode&) = delete;
  virtual ~SimNode() = default;

  // Boot-up heartbeat, then pre-operational.
  void power_on(Nanos now);
  // Heartbeat when due, then the device's own periodic work.
  void service(Nanos now);

  NmtState nmt_state() const { return state_; }
  bool operational() const { return state_ == NmtState::operational; }
  NodeId node() const { return node_; }
  const std::string& name() const { return name_; }
  std::uint64_t rejected() const { return rejected_; }

  // Fault injection: the heartbeat stops (the device keeps working), or the node says nothing
  // at all (a dead device or a cut cable).
  void set_heartbeat_enabled(bool on) { heartbeat_on_ = on; }
  void set_silent(bool on) { silent_ = on; }
  bool silent() const { return silent_; }

 protected:
  can::IoStatus send(const can::CanFrame& f);
  void reject(const can::CanFrame& f, std::string_view reason);
  void serve_sdo();  // call from the constructor of devices with an object dictionary

  virtual void on_state_change(NmtState from, NmtState to, Nanos now) {
    (void)from, (void)to, (void)now;
  }
  // NMT start while already operational: stance's stimulator re-arms its keep-alive on it.
  virtual void on_start_again(Nanos now) { (void)now; }
  virtual void on_service(Nanos now) { (void)now; }
  virtual SdoAbort sdo_read(SdoAddress a, std::uint32_t& value, std::uint8_t& size) {
    (void)a, (void)value, (void)size;
    return can::canopen::sdo_abort::no_object;
  }
  virtual SdoAbort sdo_write(SdoAddress a, std::uint32_t value, std::uint8_t size) {
    (void)a, (void)value, (void)size;
    return can::canopen::sdo_abort::no_object;
  }

  can::CanEndpoint& endpoint_;

 private:
  void on_nmt(const can::CanFrame& f);
  void on_sdo(const can::CanFrame& f);
  void enter(NmtState s, Nanos now);

  NodeId node_;
  std::string name_;
  can::canopen::HeartbeatProducer heartbeat_;
  NmtState state_ = NmtState::boot_up;
  bool powered_ = false;
  bool heartbeat_on_ = true;
  bool silent_ = false;
  std::uint64_t rejected_ = 0;
};

}  // namespace stance::sim::can_devices
