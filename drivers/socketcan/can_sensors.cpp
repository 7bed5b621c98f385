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

drivers::IoResult CanForcePlates::on_configure() {
  std::string error;
  if (node_.configure(error)) return drivers::IoResult::ok;
  set_error(std::string(device_name()) + ": " + error);
  return drivers::IoResult::error;
}

drivers::IoResult CanForcePlates::on_activate() {
  std::string error;
  if (node_.acquire(error)) return drivers::IoResult::ok;
  set_error(std::string(device_name()) + ": " + error);
  return drivers::IoResult::error;
}

drivers::IoResult CanForcePlates::on_deactivate() {
  node_.release();
  return drivers::IoResult::ok;
}

drivers::IoResult CanWalkerHandles::on_configure() {
  std::string error;
  if (node_.configure(error)) return drivers::IoResult::ok;
  set_error(std::string(device_name()) + ": " + error);
  return drivers::IoResult::error;
}

drivers::IoResult CanWalkerHandles::on_activate() {
  std::string error;
  if (node_.acquire(error)) return drivers::IoResult::ok;
  set_error(std::string(device_name()) + ": " + error);
  return drivers::IoResult::error;
}

drivers::IoResult CanWalkerHandles::on_deactivate() {
  node_.release();
  return drivers::IoResult::ok;
}

drivers::IoResult CanJointSensors::on_configure() {
  std::string error;
  if (node_.configure(error)) return drivers::IoResult::ok;
  set_error(std::string(device_name()) + ": " + error);
  return drivers::IoResult::error;
}

drivers::IoResult CanJointSensors::on_activate() {
  std::string error;
  if (node_.acquire(error)) return drivers::IoResult::ok;
  set_error(std::string(device_name()) + ": " + error);
  return drivers::IoResult::error;
}

drivers::IoResult CanJointSensors::on_deactivate() {
  node_.release();
  return drivers::IoResult::ok;
}


drivers::IoResult CanForcePlates::do_read(ForcePlateSample& sample) {
  node_.service();
  sample = node_.samples().plates();
  if (std::string why = node_.problem(); !why.empty()) {
    set_error(std::string(device_name()) + ": " + why);
    return drivers::IoResult::error;
  }
  return drivers::IoResult::ok;
}

drivers::IoResult CanWalkerHandles::do_read(WalkerSample& sample) {
  node_.service();
  sample = node_.samples().walker();
  if (std::string why = node_.problem(); !why.empty()) {
    set_error(std::string(device_name()) + ": " + why);
    return drivers::IoResult::error;
  }
  return drivers::IoResult::ok;
}

drivers::IoResult CanJointSensors::do_read(JointSample& sample) {
  node_.service();
  sample = node_.samples().joints();
  if (std::string why = node_.problem(); !why.empty()) {
    set_error(std::string(device_name()) + ": " + why);
    return drivers::IoResult::error;
  }
  return drivers::IoResult::ok;
}

}  // namespace stance::can
