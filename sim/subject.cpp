#include "sim/subject.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace stance::sim {

std::string_view to_string(SubjectModel m) {
  switch (m) {
    case SubjectModel::two_plane: return "two-plane";
    case SubjectModel::three_d: return "3d";
  }
  return "?";
}

std::optional<SubjectModel> parse_subject_model(std::string_view text) {
  if (text == "two-plane") return SubjectModel::two_plane;
  if (text == "3d") return SubjectModel::three_d;
  return std::nullopt;
}

Nanos physics_step_of(const SimOptions& o) {
  if (!(o.physics_rate_hz >= 200.0 && o.physics_rate_hz <= 100000.0)) {
    throw std::invalid_argument("simulated subject: physics_rate_hz = " +
                                std::to_string(o.physics_rate_hz) +
                                " is outside 200 Hz - 100 kHz");
  }
  if (!(o.sensor_noise_scale >= 0.0) || !(o.postural_noise_scale >= 0.0) ||
      !std::isfinite(o.sensor_noise_scale) || !std::isfinite(o.postural_noise_scale)) {
    throw std::invalid_argument("simulated subject: noise scales must be finite and >= 0");
  }
  return static_cast<Nanos>(std::llround(1e9 / o.physics_rate_hz));
}

void check_subject_profile(const config::Profile& p) {
  if (p.base_of_support_mm.size() < 3) {
    throw std::invalid_argument("simulated subject: base_of_support needs >= 3 vertices");
  }
  if (!(p.plates.left_center_m.y > p.plates.right_center_m.y)) {
    throw std::invalid_argument(
        "simulated subject: the left plate centre must be left of (y greater than) the right");
  }
}

void Subject::advance_to(Nanos t) {
  while (physics_time_ + dt_ns_ <= t) {
    physics_time_ += dt_ns_;
    step(physics_time_);
  }
  if (t > now_) now_ = t;
}

void Subject::set_posture_target_mm(Vec2 target_mm) {
  if (!std::isfinite(target_mm.x) || !std::isfinite(target_mm.y)) {
    throw std::invalid_argument("simulated subject: posture target must be finite");
  }
  target_mm_ = target_mm;
}

double Subject::walker_force_n() const {
  return std::sqrt(walker_force_.x * walker_force_.x + walker_force_.y * walker_force_.y +
                   walker_force_.z * walker_force_.z);
}

std::string_view to_string(SubjectPhase p) {
  switch (p) {
    case SubjectPhase::seated: return "seated";
    case SubjectPhase::rising: return "rising";
    case SubjectPhase::standing: return "standing";
    case SubjectPhase::lowering: return "lowering";
    case SubjectPhase::fallen: return "fallen";
  }
  return "?";
}

}  // namespace stance::sim
