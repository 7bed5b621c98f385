#include "sim/world.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "core/units.hpp"
#include "sim/subject_noise.hpp"
#include "sim/world_dynamics.hpp"

namespace stance::sim {

namespace {

constexpr std::size_t kR = static_cast<std::size_t>(Side::right);
constexpr std::size_t kL = static_cast<std::size_t>(Side::left);

// Where the perturbation belt sits: "close to the center of mass" (seed 001 §2.6.2), i.e. at
// the upright centre-of-mass height, on the HAT just above the hips.
double waist_above_hip(const Anthropometry& a) { return a.upright_com_z() - a.hip_z; }

const Anthropometry& checked_body(const config::Profile& p, const SimOptions& o,
                                  const Anthropometry& a) {
  check_subject_profile(p);
  if (o.arm_support == config::ArmSupport::right_arm ||
      o.arm_support == config::ArmSupport::left_arm) {
    throw std::invalid_argument(
        "simulated subject: one-arm support needs the 3-D model (--model 3d): the two-plane "
        "model lumps both arms into one force");
  }
  return a;
}

using noise::kAnkleNoiseNm;
using noise::kCoronalNoiseNm;
using noise::kHipNoiseNm;

}  // namespace

World::World(const config::Profile& profile, const SimOptions& options)
    : Subject(physics_step_of(options)),
      profile_(profile),
      options_(options),
      body_(checked_body(profile, options, anthropometry_from(profile.subject.mass_kg,
                                                      profile.subject.height_m))),
      dt_s_(to_seconds(dt_ns_)),
      muscles_(profile.muscles, [&] {
        MuscleParams m;
        m.fatigue = options.fatigue;
        return m;
      }()),
      sag_model_(body_, waist_above_hip(body_)),
      cor_model_(body_, profile.plates.left_center_m.y, profile.plates.right_center_m.y,
                 waist_above_hip(body_)),
      knee_model_(body_, KneeParams{}),
      ue_(upper_extremity_params(profile.upper_extremity), body_.weight_n(), dt_s_),
      ankle_noise_(derive_seed(options.seed, noise::kAnkleStream), kAnkleNoiseNm * options.postural_noise_scale),
      hip_noise_(derive_seed(options.seed, noise::kHipStream), kHipNoiseNm * options.postural_noise_scale),
      coronal_noise_(derive_seed(options.seed, noise::kCoronalStream),
                     kCoronalNoiseNm * options.postural_noise_scale),
      sensor_rng_(derive_seed(options.seed, noise::kSensorStream)),
      joint_delay_(profile.joint_sensors.delay_s, dt_ns_) {
  for (const Vec2& v : profile.base_of_support_mm) {
    base_of_support_m_.push_back({mm_to_m(v.x), mm_to_m(v.y)});
  }
  if (const std::size_t erect = profile.erect_index(); erect < profile.postures.size()) {
    target_mm_ = {profile.postures[erect].target_x_mm, profile.postures[erect].target_y_mm};
  }
  pose_ = seated_pose();
  ground_ = pose_.ground;
  update_truth();
}

bool World::start_pull(const PullProfile& pull) { return actuator_.start(now_, pull); }

void World::apply_stimulation(const std::vector<safety::ChannelCommand>& channels) {
  check_stimulation(muscles_, channels);  // everything first, so a bad command changes nothing
  for (const safety::ChannelCommand& c : channels) {
    muscles_.command(c.channel, c.pw_us, c.amplitude_ma, now_);
  }
}

void World::step(Nanos t, double dt) {
  muscles_.step(t, dt);
  if (dt != follow_dt_s_) {
    follow_ = 1.0 - std::exp(-dt / ue_.params().target_follow_s);
    follow_dt_s_ = dt;
  }
  const double follow = follow_;
  com_reference_filtered_m_.x += follow * (com_reference_m_.x - com_reference_filtered_m_.x);
  com_reference_filtered_m_.y += follow * (com_reference_m_.y - com_reference_filtered_m_.y);
  cop_reference_filtered_m_.x += follow * (cop_reference_m_.x - cop_reference_filtered_m_.x);
  cop_reference_filtered_m_.y += follow * (cop_reference_m_.y - cop_reference_filtered_m_.y);
  pull_force_ = actuator_.force(t);
  switch (phase_) {
    case SubjectPhase::standing: step_standing(t, dt); break;
    case SubjectPhase::rising:
    case SubjectPhase::lowering: step_transfer(t); break;
    case SubjectPhase::seated:
    case SubjectPhase::fallen: break;
  }
}

void World::step_standing(Nanos t, double dt) {
  const double ankle_noise = ankle_noise_.step(dt);
  const double hip_noise = hip_noise_.step(dt);
  const double coronal_noise = coronal_noise_.step(dt);
  Vec3 walker{};
  if (options_.walker) {
    update_reference();
    const WalkerErrors e = walker_errors(sag_, cor_);
    const Vec2 f = ue_.step(e.error, e.rate, e.cop);
    walker = {f.x, f.y, ue_.support_n()};
  }
  const Dynamics d = evaluate(sag_, cor_, knees_, walker, pull_force_, ankle_noise, hip_noise,
                              coronal_noise);
  ground_ = d.ground;
  walker_force_ = walker;

  // Semi-implicit Euler: velocities from this step's accelerations, then positions.
  sag_.leg_rate += d.sagittal.leg * dt;
  sag_.hat_rate += d.sagittal.hat * dt;
  sag_.leg += sag_.leg_rate * dt;
  sag_.hat += sag_.hat_rate * dt;
  cor_.sway_rate += d.sway_accel * dt;
  cor_.sway += cor_.sway_rate * dt;
  for (std::size_t s = 0; s < 2; ++s) {
    knee_model_.step(knees_[s], dt, d.knee_load_n[s], d.knee_muscle_nm[s]);
  }
  update_truth();
  if (joint_delay_.active()) joint_delay_.record(true_joints());
  check_falls(t);
}

World::Dynamics World::evaluate(const SagittalState& sag, const CoronalState& cor,
                                const std::array<KneeState, 2>& knees, Vec3 walker,
                                Vec2 pull, double ankle_noise, double hip_noise,
                                double coronal_noise) const {
  Dynamics d;
  JointKinematics k;
  const HipAbduction abd = cor_model_.hip_abduction(cor);
  for (std::size_t s = 0; s < 2; ++s) {
    auto& angle = k.angle[s];
    auto& rate = k.rate[s];
    angle[static_cast<std::size_t>(MuscleDof::ankle_pf)] = -sag.leg;
    rate[static_cast<std::size_t>(MuscleDof::ankle_pf)] = -sag.leg_rate;
    angle[static_cast<std::size_t>(MuscleDof::knee_ext)] = -knees[s].flexion;
    rate[static_cast<std::size_t>(MuscleDof::knee_ext)] = -knees[s].flexion_rate;
    angle[static_cast<std::size_t>(MuscleDof::hip_ext)] = -sag.hip_flexion();
    rate[static_cast<std::size_t>(MuscleDof::hip_ext)] = -sag.hip_flexion_rate();
    angle[static_cast<std::size_t>(MuscleDof::trunk_ext)] = -sag.hip_flexion();
    rate[static_cast<std::size_t>(MuscleDof::trunk_ext)] = -sag.hip_flexion_rate();
    angle[static_cast<std::size_t>(MuscleDof::hip_abd)] = s == kL ? abd.left : abd.right;
    rate[static_cast<std::size_t>(MuscleDof::hip_abd)] = s == kL ? abd.left_rate : abd.right_rate;
  }
  JointMoments m;
  add_muscle_moments(muscles_, k, m);
  std::array<double, 2> ankle_moment_y{};
  double hip_torque = hip_noise;
  for (std::size_t s = 0; s < 2; ++s) {
    const Side side = static_cast<Side>(s);
    d.knee_muscle_nm[s] = m.at(side, MuscleDof::knee_ext);
    const double pf = m.at(side, MuscleDof::ankle_pf) +
                      passive_ankle_pf(k.angle[s][static_cast<std::size_t>(MuscleDof::ankle_pf)],
                                       k.rate[s][static_cast<std::size_t>(MuscleDof::ankle_pf)]);
    // On the leg from the foot, + forward: plantarflexion pushes the leg backward.
    ankle_moment_y[s] = -pf + 0.5 * ankle_noise;
    const double ext =
        m.at(side, MuscleDof::hip_ext) + m.at(side, MuscleDof::trunk_ext) +
        passive_hip_ext(k.angle[s][static_cast<std::size_t>(MuscleDof::hip_ext)],
                        k.rate[s][static_cast<std::size_t>(MuscleDof::hip_ext)]);
    hip_torque -= ext;  // extension rotates the HAT backward relative to the legs
  }

  SagittalLoads sl;
  sl.ankle_torque = ankle_moment_y[kR] + ankle_moment_y[kL];
  sl.hip_torque = hip_torque;
  sl.shoulder_force = {walker.x, walker.z};
  sl.waist_force = {pull.x, 0.0};
  d.sagittal = sag_model_.accelerations(sag, sl);

  // The coronal noise is an internal ab/adductor imbalance: equal and opposite at the hips.
  CoronalLoads cl;
  cl.hip_abd_l = m.at(Side::left, MuscleDof::hip_abd) +
                 passive_hip_abd(abd.left, abd.left_rate) - 0.5 * coronal_noise;
  cl.hip_abd_r = m.at(Side::right, MuscleDof::hip_abd) +
                 passive_hip_abd(abd.right, abd.right_rate) + 0.5 * coronal_noise;
  cl.shoulder_force = {walker.y, walker.z};
  cl.waist_force = {pull.y, 0.0};
  const CoronalResult cr = cor_model_.evaluate(cor, cl);
  d.sway_accel = cr.sway_accel;

  // Ground reaction: momentum balance for the totals, the coronal moment balance about the
  // floor origin for the split between the feet (see ground_reaction.hpp).
  const PlaneVec sag_rate = sag_model_.momentum_rate(sag, d.sagittal);
  const double foot_weight = body_.foot_mass * kGravity;
  GroundInputs gi;
  gi.fx = sag_rate.h - walker.x - pull.x;
  gi.fy = cr.momentum_rate.h - walker.y - pull.y;
  gi.fz = body_.weight_n() + sag_rate.v + cr.momentum_rate.v - walker.z;
  gi.ankle_y[kL] = profile_.plates.left_center_m.y;
  gi.ankle_y[kR] = profile_.plates.right_center_m.y;
  gi.ankle_moment_y = ankle_moment_y;
  gi.ankle_moment_x[kL] = cr.ankle_moment_l;
  gi.ankle_moment_x[kR] = cr.ankle_moment_r;
  gi.ankle_height = body_.ankle_z;
  gi.foot_weight_n = foot_weight;
  gi.foot_com_x = body_.foot_com_x;
  gi.load_moment = cr.angular_momentum_rate - cr.gravity_moment +
                   foot_weight * (gi.ankle_y[kL] + gi.ankle_y[kR]) - cr.external_moment -
                   (cr.ankle_moment_l + cr.ankle_moment_r) + body_.ankle_z * gi.fy;
  d.ground = solve_ground_reaction(gi, profile_.plates);
  for (std::size_t s = 0; s < 2; ++s) {
    d.knee_load_n[s] = d.ground.foot[s].wrench.fz - (body_.shank_mass + body_.foot_mass) * kGravity;
  }
  return d;
}

Vec3 World::whole_body_com(const SagittalState& sag, const CoronalState& cor) const {
  const double moving = sag_model_.moving_mass();
  const double foot = body_.foot_mass;
  const double total = body_.mass_kg;
  const PlaneVec x = sag_model_.moving_com(sag);
  const PlaneVec y = cor_model_.moving_com(cor);
  const PlaneVec y0 = cor_model_.moving_com(CoronalState{});
  const double yl = cor_model_.y_left_ankle();
  const double yr = cor_model_.y_right_ankle();
  return {(moving * x.h + 2.0 * foot * body_.foot_com_x) / total,
          (moving * y.h + foot * (yl + yr)) / total,
          (moving * (x.v + (y.v - y0.v)) + 2.0 * foot * body_.foot_com_z) / total};
}

Vec3 World::shoulder_position(const SagittalState& sag, const CoronalState& cor) const {
  const PlaneVec x = sag_model_.shoulder(sag);
  const PlaneVec y = cor_model_.pose(cor.sway).shoulder;
  const PlaneVec y0 = cor_model_.pose(0.0).shoulder;
  return {x.h, y.h, x.v + (y.v - y0.v)};
}

void World::check_falls(Nanos t) {
  if (phase_ != SubjectPhase::standing) return;
  const double deg = 180.0 / 3.14159265358979323846;
  if (!std::isfinite(sag_.leg) || !std::isfinite(sag_.hat) || !std::isfinite(cor_.sway)) {
    fall(t, "numerical: the body state is not finite");
    return;
  }
  const Vec3 com = whole_body_com(sag_, cor_);
  if (!inside_polygon(base_of_support_m_, {com.x, com.y})) {
    fall(t, "centre of mass outside the base of support at (" +
                std::to_string(std::lround(m_to_mm(com.x))) + ", " +
                std::to_string(std::lround(m_to_mm(com.y))) + ") mm");
    return;
  }
  if (std::abs(sag_.leg) > fall::kAnkleLimitRad) {
    fall(t, "ankle beyond 20 deg (leg lean " + std::to_string(std::lround(sag_.leg * deg)) +
                " deg)");
    return;
  }
  if (std::abs(sag_.hat) > fall::kTrunkLimitRad) {
    fall(t, std::string(sag_.hat > 0 ? "trunk flexion" : "trunk extension") +
                " beyond 45 deg (hips collapsed)");
    return;
  }
  for (std::size_t s = 0; s < 2; ++s) {
    const char* name = s == kL ? "left" : "right";
    if (knees_[s].flexion > kKneeCollapseRad) {
      fall(t, std::string("knee collapse: ") + name +
                  " knee flexed past 15 deg (knee extensors too weak to lock it)");
      return;
    }
    if (ground_.foot[s].wrench.fz < 0.0) {
      fall(t, std::string(name) + " foot lifted off its plate");
      return;
    }
  }
}

void World::fall(Nanos t, std::string reason) {
  if (!truth_.fallen) {
    truth_.fallen = true;
    truth_.fell_at = t;
    truth_.fall_reason = std::move(reason);
  }
  phase_ = SubjectPhase::fallen;
  sag_.leg_rate = sag_.hat_rate = 0.0;
  cor_.sway_rate = 0.0;
  for (KneeState& k : knees_) k.flexion_rate = 0.0;
  // Caught by the harness: frozen where it fell, 10 % of body weight on each foot, hands off.
  pose_ = current_pose();
  pose_.walker_force_n = {};
  const std::array<Vec2, 2> centre{profile_.plates.right_center_m,
                                   profile_.plates.left_center_m};
  for (std::size_t s = 0; s < 2; ++s) {
    pose_.ground.foot[s].wrench = Wrench{0.0, 0.0, 0.1 * body_.weight_n(), 0.0, 0.0, 0.0};
    pose_.ground.foot[s].cop_m = centre[s];
  }
  recompute_cops(pose_.ground, profile_.plates);
  ground_ = pose_.ground;
  walker_force_ = {};
  update_truth();
}

}  // namespace stance::sim
