#pragma once
// The CAN e-stop button box (estop_protocol.hpp) as the safety room's EstopInput. A press is
// the last valid state PDO saying pressed; the link is lost when the node's heartbeat is lost,
// no valid state PDO came within NetworkLayout::estop_timeout, or the bus is off. Malformed
// state PDOs are counted and ignored: they neither press nor release the button, and the
// timeout catches a node that sends only garbage.
#include "drivers/estop_input.hpp"
#include "drivers/socketcan/estop_protocol.hpp"
#include "drivers/socketcan/node_link.hpp"

namespace stance::can {

class CanEstopInput final : public drivers::EstopInput {
 public:
  explicit CanEstopInput(CanMaster& master);
  std::string_view device_name() const override { return "can_estop"; }
  const NodeLink& link() const { return link_; }

 protected:
  drivers::IoResult on_configure() override;
  drivers::IoResult on_activate() override;
  drivers::IoResult on_deactivate() override;
  drivers::IoResult do_read(drivers::EstopState& state) override;

 private:
  CanMaster& master_;
  NodeLink link_;
  bool seen_ = false;
  bool pressed_ = false;
  Nanos state_at_ = 0;
  Nanos active_since_ = 0;
};

}  // namespace stance::can
