#include "drivers/socketcan/can_sensors.hpp"

namespace stance::can {

namespace {
constexpr Nanos kAliveTimeout = from_seconds(1.0);
}  // namespace

CanSensorNode::CanSensorNode(CanMaster& master)
    : master_(master), link_(master, master.layout().sensors, "sensor node") {
  const NetworkLayout& l = master.layout();
  master_.endpoint().on(canopen::cob::tpdo1 + l.sensors, [this](const CanFrame& f) {
    const Decoded<sensor::SensorFrame> s = sensor::decode_sensor_frame(master_.layout(), f);
    if (!s) {
      master_.endpoint().reject(f, s.error);
      return;
    }
    assembler_.add(*s, f.timestamp);
  });
}

bool CanSensorNode::configure(std::string& error) {
  return link_.heartbeat().seen() || link_.await_alive(kAliveTimeout, error);
}

bool CanSensorNode::acquire(std::string& error) {
  if (users_ == 0 && !link_.start(kAliveTimeout, error)) return false;
  ++users_;
  return true;
}

void CanSensorNode::release() {
  if (users_ > 0 && --users_ == 0) link_.stop();
}

}  // namespace stance::can
