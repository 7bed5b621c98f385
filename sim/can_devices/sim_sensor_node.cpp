#include "sim/can_devices/sim_sensor_node.hpp"

#include "drivers/socketcan/estop_protocol.hpp"
#include "drivers/socketcan/sensor_protocol.hpp"

namespace stance::sim::can_devices {

SimSensorNode::SimSensorNode(can::CanEndpoint& endpoint, const can::NetworkLayout& layout,
                             Subject& world)
    : SimNode(endpoint, layout.sensors, layout.heartbeat_period, "sensor node"),
      layout_(layout),
      world_(world) {}

void SimSensorNode::on_sync(Nanos now) {
  (void)now;
  if (!operational() || !sampling_ || world_.engine_fault()) return;
  // Same order as the control loop reads the simulated drivers: plates, walker, then joints.
  const ForcePlateSample plates = world_.plates();
  const WalkerSample walker = world_.walker();
  const JointSample joints = world_.joints();
  for (const can::CanFrame& f : can::sensor::encode_sample(layout_, sequence_, plates, walker, joints)) {
    send(f);
  }
  sequence_ = (sequence_ + 1) & 0x0F;
  ++samples_;
}

SimEstopNode::SimEstopNode(can::CanEndpoint& endpoint, const can::NetworkLayout& layout)
    : SimNode(endpoint, layout.estop, layout.heartbeat_period, "e-stop button"), layout_(layout) {}

void SimEstopNode::set_pressed(bool p, Nanos now) {
  if (p == pressed_) return;
  pressed_ = p;
  if (operational()) send_state(now);
}

void SimEstopNode::send_state(Nanos now) {
  send(can::estop::encode_state(layout_, {pressed_, counter_++}));
  last_sent_ = now;
  sent_ = true;
}

void SimEstopNode::on_state_change(NmtState from, NmtState to, Nanos now) {
  (void)from;
  if (to == NmtState::operational) send_state(now);
}

void SimEstopNode::on_service(Nanos now) {
  if (operational() && (!sent_ || now - last_sent_ >= layout_.estop_period)) send_state(now);
}

}  // namespace stance::sim::can_devices
