#include "app/motion_signals.hpp"

#include <algorithm>
#include <cmath>

namespace stance::app {

MotionSignals::MotionSignals(Nanos control_period, Nanos speed_window, double walker_tau_s)
    : window_samples_(static_cast<std::size_t>(
          std::max<Nanos>(1, (speed_window + control_period / 2) / std::max<Nanos>(control_period, 1)))),
      window_s_(to_seconds(control_period) * static_cast<double>(window_samples_)),
      walker_tau_s_(walker_tau_s),
      cop_ring_(2 * window_samples_) {}

void MotionSignals::update(Nanos now, bool cop_valid, Vec2 cop_mm, Vec3 walker_n,
                           Reference reference) {
  const double dt = have_t_ ? to_seconds(now - last_t_) : 0.0;
  last_t_ = now;
  have_t_ = true;
  if (cop_valid && std::isfinite(cop_mm.x) && std::isfinite(cop_mm.y)) {
    cop_ring_[ring_next_] = cop_mm;
    ring_next_ = (ring_next_ + 1) % cop_ring_.size();
    ring_count_ = std::min(ring_count_ + 1, cop_ring_.size());
  } else {
    ring_count_ = 0;  // a gap: the speed restarts from fresh samples
  }
  if (ring_count_ == cop_ring_.size()) {
    Vec2 recent{}, earlier{};
    std::size_t at = ring_next_;  // the oldest sample; wrapped by hand, not by % per sample
    for (std::size_t k = 0; k < cop_ring_.size(); ++k) {
      const Vec2 c = cop_ring_[at];
      if (++at == cop_ring_.size()) at = 0;
      Vec2& sum = k < window_samples_ ? earlier : recent;
      sum.x += c.x;
      sum.y += c.y;
    }
    const double n = static_cast<double>(window_samples_);
    speed_mm_s_ = std::hypot((recent.x - earlier.x) / n, (recent.y - earlier.y) / n) / window_s_;
  }
  if (std::isfinite(walker_n.x) && std::isfinite(walker_n.y) && std::isfinite(walker_n.z)) {
    if (!have_walker_ || reference == Reference::snap) {
      walker_ref_ = walker_n;
      have_walker_ = true;
    } else if (reference == Reference::track && dt > 0.0) {
      const double a = dt / (walker_tau_s_ + dt);
      walker_ref_.x += a * (walker_n.x - walker_ref_.x);
      walker_ref_.y += a * (walker_n.y - walker_ref_.y);
      walker_ref_.z += a * (walker_n.z - walker_ref_.z);
    }
    walker_change_n_ = std::sqrt((walker_n.x - walker_ref_.x) * (walker_n.x - walker_ref_.x) +
                                 (walker_n.y - walker_ref_.y) * (walker_n.y - walker_ref_.y) +
                                 (walker_n.z - walker_ref_.z) * (walker_n.z - walker_ref_.z));
  }
}

}  // namespace stance::app
