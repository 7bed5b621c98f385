#pragma once
// The pure delay of the simulated joint sensors ([joint_sensors] delay_s, config/profile.hpp),
// shared by both rungs: the true joint angles and rates are recorded every physics step while
// the body is simulated, and a reading returns those of `delay` ago (the oldest recorded, when
// the body has been simulated for less than that). With delay 0 nothing is recorded and the
// present state is read, as before the table existed.
#include <array>
#include <cstddef>
#include <vector>

#include "core/sensors.hpp"
#include "core/time.hpp"

namespace stance::sim {

struct JointState {
  std::array<double, kJointCount> angle{};
  std::array<double, kJointCount> rate{};
};

class JointSensorDelay {
 public:
  // Throws std::invalid_argument for a negative delay or a non-positive step.
  JointSensorDelay(double delay_s, Nanos physics_step);
  bool active() const { return steps_ > 0; }
  void clear() { count_ = 0; }
  void record(const JointState& now);
  // The state `delay` ago; `now` when inactive or nothing was recorded yet.
  const JointState& read(const JointState& now) const;

 private:
  std::size_t steps_ = 0;  // delay in physics steps
  std::vector<JointState> ring_;
  std::size_t head_ = 0, count_ = 0;
};

}  // namespace stance::sim
