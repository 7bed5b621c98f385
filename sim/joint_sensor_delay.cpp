#include "sim/joint_sensor_delay.hpp"

#include <cmath>
#include <stdexcept>

namespace stance::sim {

JointSensorDelay::JointSensorDelay(double delay_s, Nanos physics_step) {
  if (!(delay_s >= 0.0) || physics_step <= 0) {
    throw std::invalid_argument("joint sensors: delay must be >= 0 and the physics step > 0");
  }
  steps_ = static_cast<std::size_t>(std::llround(delay_s * 1e9 / static_cast<double>(physics_step)));
  ring_.resize(steps_ + 1);
}

void JointSensorDelay::record(const JointState& now) {
  if (!active()) return;
  head_ = (head_ + 1) % ring_.size();
  ring_[head_] = now;
  if (count_ < ring_.size()) ++count_;
}

const JointState& JointSensorDelay::read(const JointState& now) const {
  if (!active() || count_ == 0) return now;
  // The entry `steps_` before the newest, or the oldest there is.
  const std::size_t back = std::min(steps_, count_ - 1);
  return ring_[(head_ + ring_.size() - back) % ring_.size()];
}

}  // namespace stance::sim
