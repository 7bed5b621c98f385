// The standing posture a stimulation pattern holds: what the subject settles into after the
// sit-to-stand transfer and whenever the display's target moves, and so the walker's
// reference (upper_extremity.hpp). Static: both joints and the coronal linkage at rest.
#include <algorithm>
#include <cmath>
#include <limits>

#include "core/units.hpp"
#include "sim/static_solve.hpp"
#include "sim/world.hpp"
#include "sim/world_dynamics.hpp"

namespace stance::sim {

namespace {

// The most steady arm force the subject will use to hold the CoP on the target: 15 % of body
// weight (seed 000 §III.C cites 3-55 %, 17 % on average, for implanted FNS standers, its ref
// [37]). Past that, or past the postural limits below, the subject holds the CoP as close to
// the target as they can instead.
constexpr double kComfortFractionBw = 0.15;
constexpr double kBaseOfSupportMarginM = 0.05;  // the subject keeps clear of the edges
constexpr double kMaxLegLeanRad = 0.2;
constexpr double kMaxHatPitchRad = 0.5;
constexpr double kMaxSwayRad = 0.15;

}  // namespace

BodyPose World::solve_standing_pose(Vec2& walker_hold, int scan_steps) const {
  const Vec2 target{mm_to_m(target_mm_.x), mm_to_m(target_mm_.y)};
  const bool walker = options_.walker;
  const double support = walker ? ue_.support_n() : 0.0;
  const double cap = walker ? std::min(kComfortFractionBw * body_.weight_n(), ue_.max_force_n()) : 0.0;
  const double com_height = sag_model_.moving_com(SagittalState{}).v - body_.ankle_z;
  const double lean = std::asin(std::clamp(target.x / com_height, -0.5, 0.5));
  const std::array<KneeState, 2> locked{};
  const auto inside = [&](const SagittalState& s, const CoronalState& c) {
    const Vec3 com = whole_body_com(s, c);
    return distance_inside_polygon(base_of_support_m_, {com.x, com.y}) >= kBaseOfSupportMarginM;
  };

  // Sagittal. Unknowns leg, HAT (and the arms' force): both joints static with the CoP on the
  // target. Without a walker the CoP cannot be chosen: the centre of mass goes over the target
  // and the ankles are left to gravity (the subject falls unless the muscles hold them).
  const auto statics = [&](double leg, double hat, double fx) {
    return evaluate({leg, hat, 0.0, 0.0}, CoronalState{}, locked, {fx, 0.0, support}, {}, 0, 0,
                    0);
  };
  const auto sag_valid = [&](const SagittalState& s, double fx) {
    return std::abs(s.leg) <= kMaxLegLeanRad && std::abs(s.hat) <= kMaxHatPitchRad &&
           std::abs(fx) <= cap + 1e-9 && inside(s, CoronalState{});
  };
  std::array<double, 3> sag{lean, lean, 0.0};
  bool sag_ok = false;
  if (walker) {
    const auto exact = [&](const std::array<double, 3>& x) -> std::array<double, 3> {
      const Dynamics d = statics(x[0], x[1], x[2]);
      return {d.sagittal.leg, d.sagittal.hat, 100.0 * (d.ground.cop_m.x - target.x)};
    };
    sag_ok = newton_solve<3>(exact, sag, {1e-4, 1e-4, 1e-2}, {0.05, 0.05, 20.0}, 1e-7) &&
             sag_valid({sag[0], sag[1], 0.0, 0.0}, sag[2]);
    if (!sag_ok) {
      // Out of reach: scan the arms' force and keep the static posture whose CoP comes
      // closest to the target.
      double best = std::numeric_limits<double>::infinity();
      for (int i = -scan_steps; i <= scan_steps; ++i) {
        const double fx = cap * i / scan_steps;
        std::array<double, 2> x{lean, lean};
        const auto at_force = [&](const std::array<double, 2>& y) -> std::array<double, 2> {
          const Dynamics d = statics(y[0], y[1], fx);
          return {d.sagittal.leg, d.sagittal.hat};
        };
        if (!newton_solve<2>(at_force, x, {1e-4, 1e-4}, {0.05, 0.05}, 1e-7)) continue;
        if (!sag_valid({x[0], x[1], 0.0, 0.0}, fx)) continue;
        const double miss = std::abs(statics(x[0], x[1], fx).ground.cop_m.x - target.x);
        if (miss < best) {
          best = miss;
          sag = {x[0], x[1], fx};
          sag_ok = true;
        }
      }
    }
  } else {
    const auto unsupported = [&](const std::array<double, 2>& x) -> std::array<double, 2> {
      const SagittalState s{x[0], x[1], 0.0, 0.0};
      return {statics(x[0], x[1], 0.0).sagittal.hat,
              100.0 * (whole_body_com(s, CoronalState{}).x - target.x)};
    };
    std::array<double, 2> x{lean, lean};
    sag_ok = newton_solve<2>(unsupported, x, {1e-4, 1e-4}, {0.05, 0.05}, 1e-7) &&
             std::abs(x[0]) <= kMaxLegLeanRad && std::abs(x[1]) <= kMaxHatPitchRad;
    sag = {x[0], x[1], 0.0};
  }
  if (!sag_ok) sag = {lean, lean, 0.0};  // nothing holds it: start straight; it will fall
  const SagittalState sag_state{sag[0], sag[1], 0.0, 0.0};

  // Coronal, with the sagittal posture found: the same for the sideways sway.
  const auto cor_statics = [&](double sway, double fy) {
    return evaluate(sag_state, {sway, 0.0}, locked, {sag[2], fy, support}, {}, 0, 0, 0);
  };
  const auto cor_valid = [&](double sway, double fy) {
    return std::abs(sway) <= kMaxSwayRad && std::hypot(sag[2], fy) <= cap + 1e-9 &&
           inside(sag_state, {sway, 0.0});
  };
  std::array<double, 2> cor{0.0, 0.0};
  bool cor_ok = false;
  if (walker) {
    const auto exact = [&](const std::array<double, 2>& x) -> std::array<double, 2> {
      const Dynamics d = cor_statics(x[0], x[1]);
      return {d.sway_accel, 100.0 * (d.ground.cop_m.y - target.y)};
    };
    cor_ok = newton_solve<2>(exact, cor, {1e-4, 1e-2}, {0.05, 20.0}, 1e-7) &&
             cor_valid(cor[0], cor[1]);
    if (!cor_ok) {
      const double room = std::sqrt(std::max(0.0, cap * cap - sag[2] * sag[2]));
      double best = std::numeric_limits<double>::infinity();
      for (int i = -scan_steps; i <= scan_steps; ++i) {
        const double fy = room * i / scan_steps;
        std::array<double, 1> x{0.0};
        const auto at_force = [&](const std::array<double, 1>& y) -> std::array<double, 1> {
          return {cor_statics(y[0], fy).sway_accel};
        };
        if (!newton_solve<1>(at_force, x, {1e-4}, {0.05}, 1e-7) || !cor_valid(x[0], fy)) continue;
        const double miss = std::abs(cor_statics(x[0], fy).ground.cop_m.y - target.y);
        if (miss < best) {
          best = miss;
          cor = {x[0], fy};
          cor_ok = true;
        }
      }
    }
  } else {
    const auto unsupported = [&](const std::array<double, 1>& x) -> std::array<double, 1> {
      return {100.0 * (whole_body_com(sag_state, {x[0], 0.0}).y - target.y)};
    };
    std::array<double, 1> x{0.0};
    cor_ok = newton_solve<1>(unsupported, x, {1e-4}, {0.05}, 1e-7) && std::abs(x[0]) <= kMaxSwayRad;
    cor = {x[0], 0.0};
  }
  if (!cor_ok) cor = {0.0, 0.0};

  walker_hold = {sag[2], cor[1]};
  return pose_of(sag_state, CoronalState{cor[0], 0.0}, {walker_hold.x, walker_hold.y, support});
}

World::WalkerErrors World::walker_errors(const SagittalState& sag,
                                         const CoronalState& cor) const {
  // Shoulder error = centre-of-mass offset from the reference posture's, scaled to the
  // shoulders (see upper_extremity.hpp). The reference is for the whole body; the feet do not
  // move, so the moving bodies' centre of mass has its own reference.
  const double moving = sag_model_.moving_mass();
  const double feet = 2.0 * body_.foot_mass;
  const double total = moving + feet;
  const Vec2 r = com_reference_filtered_m_;
  const double follow = ue_.params().target_follow_s;
  const Vec2 r_rate{(com_reference_m_.x - r.x) / follow, (com_reference_m_.y - r.y) / follow};
  const Vec2 moving_ref{
      (total * r.x - feet * body_.foot_com_x) / moving,
      (total * r.y - body_.foot_mass * (cor_model_.y_left_ankle() + cor_model_.y_right_ankle())) /
          moving};

  const PlaneVec com_x = sag_model_.moving_com(sag);
  const PlaneVec com_x_rate = sag_model_.moving_com_velocity(sag);
  const PlaneVec shoulder_x = sag_model_.shoulder(sag);
  // Leaning the whole body about the ankles moves a point by its height above them.
  const double ratio_x = (shoulder_x.v - body_.ankle_z) / (com_x.v - body_.ankle_z);
  const PlaneVec com_y = cor_model_.moving_com(cor);
  const PlaneVec com_y_jac = cor_model_.com_jacobian(cor.sway);
  const double ratio_y = cor_model_.shoulder_jacobian(cor.sway).h / com_y_jac.h;

  WalkerErrors e;
  e.error = {(com_x.h - moving_ref.x) * ratio_x, (com_y.h - moving_ref.y) * ratio_y};
  e.rate = {(com_x_rate.h - total / moving * r_rate.x) * ratio_x,
            (com_y_jac.h * cor.sway_rate - total / moving * r_rate.y) * ratio_y};
  // The display shows the CoP the plates measure; the subject sees the last step's.
  e.cop = {(ground_.cop_m.x - cop_reference_filtered_m_.x) * ratio_x,
           (ground_.cop_m.y - cop_reference_filtered_m_.y) * ratio_y};
  return e;
}

void World::update_reference() {
  if (std::abs(target_mm_.x - solved_target_mm_.x) < 0.5 &&
      std::abs(target_mm_.y - solved_target_mm_.y) < 0.5) {
    return;
  }
  Vec2 hold{};
  const BodyPose p = solve_standing_pose(hold);
  solved_target_mm_ = target_mm_;
  com_reference_m_ = {p.com_m.x, p.com_m.y};
  cop_reference_m_ = p.ground.cop_m;
  ue_.set_steady(hold, {});  // at the new reference the shoulder error is zero
}

}  // namespace stance::sim
