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

CanSensorNode::SampleMark CanSensorNode::mark() const {
  return {assembler_.plates().left.sequence, assembler_.walker().sequence, assembler_.joints().sequence};
}

bool CanSensorNode::answered_since(const SampleMark& m) const {
  const SampleMark now = mark();
  return now.plates != m.plates && now.walker != m.walker && now.joints != m.joints;
}

std::string CanSensorNode::missing_since(const SampleMark& m) const {
  const SampleMark now = mark();
  std::string missing;
  if (now.plates == m.plates) missing += " force plates";
  if (now.walker == m.walker) missing += " walker";
  if (now.joints == m.joints) missing += " joint angles";
  return missing;
}

std::string CanSensorNode::await_samples_after(const SampleMark& m, Nanos timeout) {
  if (master_.await([&] { return answered_since(m); }, timeout)) return {};
  return missing_since(m);
}

}  // namespace stance::can
