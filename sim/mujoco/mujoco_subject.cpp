#include "sim/mujoco/mujoco_subject.hpp"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>

#include "core/units.hpp"
#include "sim/joint_moments.hpp"
#include "sim/mujoco/engine_messages.hpp"
#include "sim/subject_noise.hpp"

namespace stance::sim {

namespace {

using mujoco::Hinge;
using mujoco::kHingeCount;
constexpr std::size_t kR = static_cast<std::size_t>(Side::right);
constexpr std::size_t kL = static_cast<std::size_t>(Side::left);
constexpr std::size_t h_(Hinge h) { return static_cast<std::size_t>(h); }
constexpr std::size_t j_(Joint j) { return static_cast<std::size_t>(j); }
constexpr std::size_t d_(MuscleDof d) { return static_cast<std::size_t>(d); }

struct LegHinges {
  Hinge hip_flexion, hip_abduction, hip_rotation, knee, ankle_pf, ankle_inv;
};
constexpr std::array<LegHinges, 2> kLeg{{
    {Hinge::r_hip_flexion, Hinge::r_hip_abduction, Hinge::r_hip_internal_rotation,
     Hinge::r_knee_flexion, Hinge::r_ankle_plantarflexion, Hinge::r_ankle_inversion},
    {Hinge::l_hip_flexion, Hinge::l_hip_abduction, Hinge::l_hip_internal_rotation,
     Hinge::l_knee_flexion, Hinge::l_ankle_plantarflexion, Hinge::l_ankle_inversion},
}};

// Linear passive stiffness where rung 1 has no DOF (assumed; N*m/rad, order of magnitude of
// in-vivo passive joint stiffness near neutral): the lumbar spine in flexion/extension and
// lateral bend 150, in axial rotation 100 (the osteoligamentous lumbar spine with the trunk's
// passive tissues; seed 000 §II.A's trunk model, its ref [24], is not given numerically); the
// hip rotators 20. The lumbar value exceeds the head-arms-trunk's gravitational stiffness
// (~34 kg x 9.81 x 0.3 m ~ 100 N*m/rad for S1), so the trunk does not fold on its own when the
// erector spinae are off; the engine's joint damping (2 N*m*s/rad, mjcf_model.cpp) adds to it.
constexpr double kLumbarSagittalK = 150.0;
constexpr double kLumbarLateralK = 150.0;
constexpr double kLumbarAxialK = 100.0;
constexpr double kHipRotationK = 20.0;

// The lumbar spine's end-range stop in extension (assumed, as rung 1's hip stop in
// sim/joint_moments.cpp, whose lumbar spine is lumped into the hip): 2 (e^u - 1 - u) N*m with
// u = extension / 0.03 rad, stiff from neutral on: seed 001 §1 describes maximal hip and trunk
// extensor stimulation giving "the nominal upright posture with the head, trunk, pelvis and
// legs aligned vertically", not a backward fold. Value and slope are zero at neutral.
double lumbar_extension_stop(double extension_rad) {
  if (extension_rad <= 0.0) return 0.0;
  const double u = extension_rad / 0.03;
  return 2.0 * (std::exp(u) - 1.0 - u);
}

// How fast the subject leans their arms' reference toward the display's target when the CoP is
// off it (assumed: 2 s, slower than the body's sway so that it does not chase it, and well
// inside seed 001's 5 s between pulls).
constexpr double kReferenceLeanS = 2.0;
// Rung 1's posture solve keeps the centre of mass this far inside the base of support
// (sim/world_posture.cpp).
constexpr double kComMarginM = 0.050;

// The release posture's settle: how long a copy stands before the rise may end in its posture,
// and how many of its physics steps it takes per physics step of the rise. At 4 a settle
// completes in 0.5 s of the rise and the next one starts from the stimulation then, so the
// posture follows the ramping stimulation (as rung 1 re-solves its posture) while a 10 ms tick
// advances the copy by 40 steps, not 2000 at once.
constexpr double kReleaseSettleS = 2.0;
constexpr std::int64_t kSettlePace = 4;

// Steps the welds get to take the load at release (50 ms at 1 kHz: the welds' time constant is
// 2 ms).
constexpr int kWeldSettleSteps = 50;

// Fall limits as rung 1's (sim/world.hpp fall::), plus the knee: rung 1's knee collapses past
// 15 deg of flexion (sim/knee.hpp).
constexpr double kKneeCollapseRad = 15.0 * std::numbers::pi / 180.0;
// A weld that has let its foot move this far is no longer a foot on a plate.
constexpr double kWeldDriftLimitM = 0.005;

// Engine warnings that mean the state can no longer be trusted.
constexpr std::array<std::pair<int, const char*>, 5> kFatalWarnings{{
    {mjWARN_INERTIA, "near-singular inertia matrix"},
    {mjWARN_CNSTRFULL, "constraint buffer full"},
    {mjWARN_BADQPOS, "bad number in qpos"},
    {mjWARN_BADQVEL, "bad number in qvel"},
    {mjWARN_BADQACC, "bad number in qacc"},
}};

int id_of(const mjModel* m, int type, std::string_view name) {
  const int id = mj_name2id(m, type, std::string(name).c_str());
  if (id < 0) throw std::logic_error("3-D subject: the model has no '" + std::string(name) + "'");
  return id;
}

std::string fixed(double v, int digits) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

}  // namespace

MujocoSubject::MujocoSubject(const config::Profile& profile, const SimOptions& options)
    : Subject(physics_step_of(options)),
      profile_(profile),
      options_(options),
      segments_(mujoco::segment_parameters_from(profile.subject.mass_kg, profile.subject.height_m)),
      dt_s_(to_seconds(dt_ns_)),
      muscles_(profile.muscles,
               [&] {
                 MuscleParams p;
                 p.fatigue = options.fatigue;
                 return p;
               }()),
      muscle_arms_(muscles_),
      ue_(upper_extremity_params(profile.upper_extremity), segments_.weight_n(), dt_s_),
      ankle_noise_(derive_seed(options.seed, noise::kAnkleStream),
                   noise::kAnkleNoiseNm * options.postural_noise_scale),
      hip_noise_(derive_seed(options.seed, noise::kHipStream),
                 noise::kHipNoiseNm * options.postural_noise_scale),
      coronal_noise_(derive_seed(options.seed, noise::kCoronalStream),
                     noise::kCoronalNoiseNm * options.postural_noise_scale),
      sensor_rng_(derive_seed(options.seed, noise::kSensorStream)),
      joint_delay_(profile.joint_sensors.delay_s, dt_ns_),
      mjcf_(mujoco::mjcf_for(profile, segments_, dt_s_)),
      engine_(mjcf_) {
  check_subject_profile(profile);
  for (std::size_t h = 0; h < kHingeCount; ++h) {
    const int jnt = id_of(engine_.model, mjOBJ_JOINT, mujoco::hinge_info(static_cast<Hinge>(h)).name);
    qpos_adr_[h] = engine_.model->jnt_qposadr[jnt];
    dof_adr_[h] = engine_.model->jnt_dofadr[jnt];
  }
  pelvis_body_ = id_of(engine_.model, mjOBJ_BODY, "pelvis");
  hat_body_ = id_of(engine_.model, mjOBJ_BODY, "hat");
  shoulder_site_ = id_of(engine_.model, mjOBJ_SITE, "shoulders");
  foot_body_ = {id_of(engine_.model, mjOBJ_BODY, "r_foot"), id_of(engine_.model, mjOBJ_BODY, "l_foot")};
  thigh_body_ = {id_of(engine_.model, mjOBJ_BODY, "r_thigh"), id_of(engine_.model, mjOBJ_BODY, "l_thigh")};
  shank_body_ = {id_of(engine_.model, mjOBJ_BODY, "r_shank"), id_of(engine_.model, mjOBJ_BODY, "l_shank")};
  weld_id_ = {id_of(engine_.model, mjOBJ_EQUALITY, "r_foot_on_plate"),
              id_of(engine_.model, mjOBJ_EQUALITY, "l_foot_on_plate")};

  // The belt sits at the upright centre-of-mass height (seed 001 §2.6.2: "close to the
  // center of mass"), as in rung 1.
  mj_forward(engine_.model, engine_.data);
  standing_com_ = com();
  standing_shoulders_ = shoulders();
  waist_above_pelvis_ = standing_com_.z - segments_.hip_z;
  for (const Vec2& v : profile.base_of_support_mm) {
    base_of_support_m_.push_back({mm_to_m(v.x), mm_to_m(v.y)});
  }
  if (const std::size_t erect = profile.erect_index(); erect < profile.postures.size()) {
    target_mm_ = {profile.postures[erect].target_x_mm, profile.postures[erect].target_y_mm};
  }
  show(canonical_pose(0.0));
  update_truth();
  // A rise keeps two copies alive at once (the settled target and the one settling): their
  // data is allocated here, not in the tick that starts them (engine.hpp).
  engine_.reserve_copies(2);
}

MujocoSubject::~MujocoSubject() = default;

std::unique_ptr<MujocoSubject> MujocoSubject::snapshot() const {
  std::unique_ptr<MujocoSubject> copy(new MujocoSubject(*this));
  // A settle in progress is this subject's own: the copy continues one of its own.
  if (settling_) copy->settling_ = settling_->snapshot();
  return copy;
}

double MujocoSubject::hinge_angle(Hinge h) const { return engine_.data->qpos[qpos_adr_[h_(h)]]; }
double MujocoSubject::hinge_rate(Hinge h) const { return engine_.data->qvel[dof_adr_[h_(h)]]; }
double MujocoSubject::muscle_moment(Hinge h) const { return muscle_moment_[h_(h)]; }

bool MujocoSubject::start_pull(const PullProfile& pull) { return actuator_.start(now_, pull); }

void MujocoSubject::apply_stimulation(const std::vector<safety::ChannelCommand>& channels) {
  check_stimulation(muscles_, channels);  // everything first, so a bad command changes nothing
  for (const safety::ChannelCommand& c : channels) {
    muscles_.command(c.channel, c.pw_us, c.amplitude_ma, now_);
  }
}

void MujocoSubject::begin_rise(Nanos now, Nanos duration) {
  advance_to(now);
  check_transfer_duration("begin_rise", duration);
  if (phase_ == SubjectPhase::fallen) {
    throw std::logic_error("begin_rise: the subject fell; seat them first (begin_sit)");
  }
  if (phase_ == SubjectPhase::rising || phase_ == SubjectPhase::standing) return;
  transfer_from_ = phase_ == SubjectPhase::lowering ? shown_ : canonical_pose(0.0);
  transfer_start_ = physics_time_;
  transfer_duration_ = duration;
  phase_ = SubjectPhase::rising;
  // Nothing has settled yet: the rise aims at the reference posture until the first settle
  // completes, 0.5 s into the rise, while the blend has barely left the chair (7 % of the way
  // in a 3 s rise).
  settled_.reset();
  start_settle();
  update_truth();
}

void MujocoSubject::start_settle() {
  // The posture this stimulation holds, found by letting a copy of the subject stand from the
  // reference posture for kReleaseSettleS with the muscles as they are now (rung 1 solves it
  // statically, sim/world_posture.cpp). The rise ends there and the dynamics are released
  // from it with the arms already carrying their steady load, as a subject rises into the
  // posture the stimulation gives and takes up the walker on the way. The copy is advanced
  // by advance_settle(), a few of its steps per step of the rise: its result depends on
  // physics steps only, never on how the caller slices time into advance_to calls.
  settling_.reset();
  std::shared_ptr<MujocoSubject> copy = snapshot();
  copy->settled_.reset();
  copy->engine_steps_ = 0;
  copy->release_from_reference();
  engine_steps_ += copy->engine_steps_;
  settle_steps_left_ = (from_seconds(kReleaseSettleS) + dt_ns_ - 1) / dt_ns_;
  settling_ = std::move(copy);
}

void MujocoSubject::advance_settle(Nanos t) {
  if (settling_) {
    // The copy stands with the stimulation as it is now, not as it was when it started: the
    // ramp goes on over the 0.5 s a copy takes, and a copy that kept its starting stimulation
    // ended the rise in the posture of 5/6 of the baseline (S1: the CoP controller's first
    // output after the rise then hit the interlock's slew limit).
    const std::vector<MuscleUnit>& mine = muscles_.units();
    const std::vector<MuscleUnit>& its = settling_->muscles_.units();
    for (std::size_t i = 0; i < mine.size(); ++i) {
      if (mine[i].applied_pw_us != its[i].applied_pw_us ||
          mine[i].applied_amplitude_ma != its[i].applied_amplitude_ma) {
        settling_->muscles_.command(mine[i].channel, mine[i].applied_pw_us, mine[i].applied_amplitude_ma,
                                    settling_->now_);
      }
    }
    const std::int64_t n = std::min(kSettlePace, settle_steps_left_);
    const std::uint64_t before = settling_->engine_steps_;
    settling_->advance_to(settling_->physics_time_ + n * dt_ns_);
    engine_steps_ += settling_->engine_steps_ - before;
    settle_steps_left_ -= n;
    if (settle_steps_left_ == 0) {
      // A settle that fell leaves no posture to end in (release() then starts from the
      // reference posture, and the subject falls as the copy did).
      if (settling_->phase_ == SubjectPhase::standing) {
        settled_ = std::move(settling_);
      } else {
        settled_.reset();
      }
      settling_.reset();
    }
  }
  // The next settle starts from the stimulation now, unless the rise ends at this step.
  if (!settling_ && t < transfer_start_ + transfer_duration_) start_settle();
}

void MujocoSubject::begin_sit(Nanos now, Nanos duration) {
  advance_to(now);
  check_transfer_duration("begin_sit", duration);
  if (phase_ == SubjectPhase::seated) return;
  transfer_from_ = phase_ == SubjectPhase::standing ? dynamic_pose() : shown_;
  transfer_start_ = physics_time_;
  transfer_duration_ = duration;
  phase_ = SubjectPhase::lowering;
  settling_.reset();  // a rise given up: nothing to settle
  settled_.reset();
  update_truth();
}

void MujocoSubject::step(Nanos t) {
  muscles_.step(t, dt_s_);
  pull_force_ = actuator_.force(t);
  switch (phase_) {
    case SubjectPhase::standing: step_standing(t); break;
    case SubjectPhase::rising:
    case SubjectPhase::lowering: step_transfer(t); break;
    case SubjectPhase::seated:
    case SubjectPhase::fallen: break;
  }
}

void MujocoSubject::step_transfer(Nanos t) {
  const double s = std::min(
      1.0, static_cast<double>(t - transfer_start_) / static_cast<double>(transfer_duration_));
  const double smooth = s * s * (3.0 - 2.0 * s);  // starts and ends at rest, as rung 1
  if (phase_ == SubjectPhase::rising) advance_settle(t);
  const StaticPose end = phase_ == SubjectPhase::lowering ? canonical_pose(0.0)
                         : settled_                       ? settled_->dynamic_pose()
                                                          : canonical_pose(1.0);
  show(blend(transfer_from_, end, smooth));
  if (t >= transfer_start_ + transfer_duration_) {
    if (phase_ == SubjectPhase::rising) {
      release();
      return;
    }
    phase_ = SubjectPhase::seated;
    ue_.reset();
    show(canonical_pose(0.0));
  }
  update_truth();
}

void MujocoSubject::release() {
  settling_.reset();  // a settle still in progress (a rise not a multiple of 0.5 s) is too late
  if (!settled_) {
    // The last settle fell (so will the subject, from the start), or the rise was shorter than
    // one settle (0.5 s) and none completed: the reference posture, the arms unloaded.
    release_from_reference();
    return;
  }
  // Continue from the settled copy: its body, its arms' state and reference, its plates.
  mj_copyData(engine_.data, engine_.model, settled_->engine_.data);
  engine_.data->time = to_seconds(physics_time_);  // the engine's clock (in its messages) is ours
  ue_ = settled_->ue_;
  shoulder_reference_ = settled_->shoulder_reference_;
  target_at_release_mm_ = settled_->target_at_release_mm_;
  foot_wrench_ = settled_->foot_wrench_;
  cop_m_ = settled_->cop_m_;
  walker_force_ = settled_->walker_force_;
  joint_delay_ = settled_->joint_delay_;  // the settle's recent past, as the sensors saw it
  settled_.reset();
  phase_ = SubjectPhase::standing;
  update_truth();
}

void MujocoSubject::release_from_reference() {
  // From the reference posture at rest, the arms unloaded.
  // The welds are soft constraints that carry nothing at zero violation: let them take the
  // body's weight first, with the joints held in the reference posture (staff steadying the
  // subject), so that the first free step does not start with a drop into the welds.
  mj_resetData(engine_.model, engine_.data);
  for (int i = 0; i < kWeldSettleSteps; ++i) {
    mj_step(engine_.model, engine_.data);
    for (std::size_t h = 0; h < kHingeCount; ++h) engine_.data->qpos[qpos_adr_[h]] = 0.0;
    for (int v = 0; v < engine_.model->nv; ++v) engine_.data->qvel[v] = 0.0;
  }
  engine_steps_ += kWeldSettleSteps;
  engine_.data->time = to_seconds(physics_time_);
  mj_forward(engine_.model, engine_.data);
  shoulder_reference_ = shoulders();
  target_at_release_mm_ = target_mm_;
  ue_.hold({}, {});
  joint_delay_.clear();
  phase_ = SubjectPhase::standing;
  read_ground();
  update_truth();
}

void MujocoSubject::step_standing(Nanos t) {
  mj_step1(engine_.model, engine_.data);
  apply_forces();
  mj_step2(engine_.model, engine_.data);
  ++engine_steps_;
  if (check_engine(t)) return;
  read_ground();
  update_truth();
  if (joint_delay_.active()) joint_delay_.record(true_joints());
  check_falls(t);
}

void MujocoSubject::apply_forces() {
  // Muscles: the shared table's moments (sim/muscle_table.cpp) at this state's joint angles,
  // each scaled by its Delp 1990 moment arm's ratio to the reference posture's
  // (arm_scaled_moments.hpp), each positive in its DOF's sense, onto the hinges whose positive
  // sense they match.
  JointKinematics k;
  const double lumbar_flexion = hinge_angle(Hinge::lumbar_flexion);
  const double lumbar_flexion_rate = hinge_rate(Hinge::lumbar_flexion);
  const double bend_left = hinge_angle(Hinge::lumbar_bend_left);
  const double bend_left_rate = hinge_rate(Hinge::lumbar_bend_left);
  for (std::size_t s = 0; s < 2; ++s) {
    const LegHinges& leg = kLeg[s];
    auto& a = k.angle[s];
    auto& r = k.rate[s];
    a[d_(MuscleDof::ankle_pf)] = hinge_angle(leg.ankle_pf);
    r[d_(MuscleDof::ankle_pf)] = hinge_rate(leg.ankle_pf);
    a[d_(MuscleDof::knee_ext)] = -hinge_angle(leg.knee);
    r[d_(MuscleDof::knee_ext)] = -hinge_rate(leg.knee);
    a[d_(MuscleDof::hip_ext)] = -hinge_angle(leg.hip_flexion);
    r[d_(MuscleDof::hip_ext)] = -hinge_rate(leg.hip_flexion);
    a[d_(MuscleDof::trunk_ext)] = -lumbar_flexion;
    r[d_(MuscleDof::trunk_ext)] = -lumbar_flexion_rate;
    a[d_(MuscleDof::hip_abd)] = hinge_angle(leg.hip_abduction);
    r[d_(MuscleDof::hip_abd)] = hinge_rate(leg.hip_abduction);
    // Quadratus lumborum bends the trunk toward its own side.
    const double toward = s == kL ? 1.0 : -1.0;
    a[d_(MuscleDof::trunk_lateral)] = toward * bend_left;
    r[d_(MuscleDof::trunk_lateral)] = toward * bend_left_rate;
  }
  JointMoments m;
  muscle_arms_.add(muscles_, k, m);
  muscle_moment_.fill(0.0);
  for (std::size_t s = 0; s < 2; ++s) {
    const Side side = static_cast<Side>(s);
    const LegHinges& leg = kLeg[s];
    muscle_moment_[h_(leg.ankle_pf)] = m.at(side, MuscleDof::ankle_pf);
    muscle_moment_[h_(leg.knee)] = -m.at(side, MuscleDof::knee_ext);
    muscle_moment_[h_(leg.hip_flexion)] = -m.at(side, MuscleDof::hip_ext);
    muscle_moment_[h_(leg.hip_abduction)] = m.at(side, MuscleDof::hip_abd);
    muscle_moment_[h_(Hinge::lumbar_flexion)] -= m.at(side, MuscleDof::trunk_ext);
    muscle_moment_[h_(Hinge::lumbar_bend_left)] +=
        (s == kL ? 1.0 : -1.0) * m.at(side, MuscleDof::trunk_lateral);
  }
  for (std::size_t h = 0; h < kHingeCount; ++h) engine_.data->ctrl[h] = muscle_moment_[h];

  // Passive moments (rung 1's, sim/joint_moments.hpp) and the postural noise (rung 1's split:
  // half the ankle noise at each ankle, on the leg forward; half the hip noise at each hip,
  // flexing; the coronal noise an ab/adductor imbalance between the hips).
  double* q = engine_.data->qfrc_applied;
  std::memset(q, 0, sizeof(double) * static_cast<std::size_t>(engine_.model->nv));
  const double ankle_noise = ankle_noise_.step(dt_s_);
  const double hip_noise = hip_noise_.step(dt_s_);
  const double coronal_noise = coronal_noise_.step(dt_s_);
  const auto add = [&](Hinge h, double v) { q[dof_adr_[h_(h)]] += v; };
  for (std::size_t s = 0; s < 2; ++s) {
    const LegHinges& leg = kLeg[s];
    add(leg.ankle_pf, passive_ankle_pf(hinge_angle(leg.ankle_pf), hinge_rate(leg.ankle_pf)) -
                          0.5 * ankle_noise);
    add(leg.knee, passive_knee_flexion_change(hinge_angle(leg.knee)));
    add(leg.hip_flexion,
        -passive_hip_ext(-hinge_angle(leg.hip_flexion), -hinge_rate(leg.hip_flexion)) +
            0.5 * hip_noise);
    add(leg.hip_abduction,
        passive_hip_abd(hinge_angle(leg.hip_abduction), hinge_rate(leg.hip_abduction)) +
            (s == kL ? -0.5 : 0.5) * coronal_noise);
    add(leg.ankle_inv,
        passive_ankle_coronal(hinge_angle(leg.ankle_inv), hinge_rate(leg.ankle_inv)));
    add(leg.hip_rotation, -kHipRotationK * hinge_angle(leg.hip_rotation));
  }
  add(Hinge::lumbar_flexion, -kLumbarSagittalK * lumbar_flexion +
                                 lumbar_extension_stop(-lumbar_flexion));
  add(Hinge::lumbar_bend_left, -kLumbarLateralK * bend_left);
  add(Hinge::lumbar_rotation_left, -kLumbarAxialK * hinge_angle(Hinge::lumbar_rotation_left));

  // The arms on the walker (sim/upper_extremity.hpp) at the shoulders. Rung 1 solves the
  // static posture the stimulation holds with the CoP on the display's target and makes it
  // the arms' reference (sim/world_posture.cpp); the 3-D model has no cheap static solve, so
  // the subject finds that posture by watching the display: the reference starts at the
  // posture they rose into (upright, qpos0), jumps with the target as rung 1's does (a target
  // shift scaled from the centre of mass's height to the shoulders'), and leans toward the
  // target while the displayed CoP is off it (time constant kReferenceLeanS). The arms thus
  // resist motion (sway, a pull) without fighting the posture the muscles and the target
  // call for, as in rung 1.
  walker_force_ = {};
  config::ArmSupport support = options_.arm_support;
  apply_perturbation(q, support);
  if (options_.walker) {
    const Vec3 p = shoulders();
    const Vec3 v = shoulder_velocity();
    const double shift_x = mm_to_m(target_mm_.x - target_at_release_mm_.x);
    const double shift_y = mm_to_m(target_mm_.y - target_at_release_mm_.y);
    const double ratio = (segments_.shoulder_z - segments_.ankle_z) /
                         (standing_com_.z - segments_.ankle_z);
    // As rung 1's posture solve, the lean stops short of putting the centre of mass within
    // kComMarginM of the base of support's edge: the subject meets a target they cannot
    // reach as closely as they safely can.
    const double lean = dt_s_ / kReferenceLeanS;
    const Vec2 step{lean * (mm_to_m(target_mm_.x) - cop_m_.x) * ratio,
                    lean * (mm_to_m(target_mm_.y) - cop_m_.y) * ratio};
    const Vec3 c = com();
    const double margin = distance_inside_polygon(base_of_support_m_, {c.x, c.y});
    // Where the step would take the centre of mass (it follows the shoulders by 1 / ratio).
    const double after =
        distance_inside_polygon(base_of_support_m_, {c.x + step.x / ratio, c.y + step.y / ratio});
    if (margin >= kComMarginM || after > margin) {
      shoulder_reference_.x += step.x;
      shoulder_reference_.y += step.y;
    }
    const Vec2 error{p.x - shoulder_reference_.x - shift_x * ratio,
                     p.y - shoulder_reference_.y - shift_y * ratio};
    const Vec2 cop_error{(cop_m_.x - mm_to_m(target_mm_.x)) * ratio,
                         (cop_m_.y - mm_to_m(target_mm_.y)) * ratio};
    const Vec2 f = ue_.step(error, {v.x, v.y}, cop_error);
    walker_force_ = {f.x, f.y, ue_.support_n()};
    Vec3 at = p;
    if (support == config::ArmSupport::right_arm || support == config::ArmSupport::left_arm) {
      // One arm: the lumped two-arm model's force, halved, at that shoulder.
      walker_force_ = {0.5 * walker_force_.x, 0.5 * walker_force_.y, 0.5 * walker_force_.z};
      at = shoulder_point(support == config::ArmSupport::left_arm ? 1.0 : -1.0);
    }
    const double force[3] = {walker_force_.x, walker_force_.y, walker_force_.z};
    const double torque[3] = {0.0, 0.0, 0.0};
    const double point[3] = {at.x, at.y, at.z};
    mj_applyFT(engine_.model, engine_.data, force, torque, point, hat_body_, q);
  }
  if (pull_force_.x != 0.0 || pull_force_.y != 0.0) {
    const double* r = engine_.data->xmat + 9 * pelvis_body_;
    const double* c = engine_.data->xpos + 3 * pelvis_body_;
    const double point[3] = {c[0] + r[2] * waist_above_pelvis_, c[1] + r[5] * waist_above_pelvis_,
                             c[2] + r[8] * waist_above_pelvis_};
    const double force[3] = {pull_force_.x, pull_force_.y, 0.0};
    const double torque[3] = {0.0, 0.0, 0.0};
    mj_applyFT(engine_.model, engine_.data, force, torque, point, pelvis_body_, q);
  }
}

Vec3 MujocoSubject::shoulder_point(double side_sign) const {
  // The shoulder joint centre, half the shoulder separation to the side in the HAT's frame.
  const double* r = engine_.data->xmat + 9 * hat_body_;
  const Vec3 m = shoulders();
  const double h = 0.5 * segments_.shoulder_separation * side_sign;
  return {m.x + r[1] * h, m.y + r[4] * h, m.z + r[7] * h};
}

bool MujocoSubject::perturbation_playing() const {
  return perturbation_ && to_seconds(physics_time_ - perturbation_start_) < perturbation_->duration_s;
}

bool MujocoSubject::start_perturbation(const config::Perturbation& p) {
  const bool sided = p.site == config::PerturbationSite::femur ||
                     p.site == config::PerturbationSite::shank ||
                     p.site == config::PerturbationSite::shoulder;
  if (sided && p.side == config::BodySide::none) {
    throw std::invalid_argument("perturbation " + p.id + ": a " + config::to_string(p.site) +
                                " perturbation needs a side");
  }
  if (phase_ != SubjectPhase::standing || perturbation_playing()) return false;
  perturbation_ = p;
  perturbation_start_ = physics_time_;
  return true;
}

void MujocoSubject::apply_perturbation(double* q, config::ArmSupport& support) {
  if (!perturbation_playing()) return;
  const config::Perturbation& p = *perturbation_;
  const Vec3 f = config::perturbation_force_n(
      p, to_seconds(physics_time_ - perturbation_start_), segments_.weight_n());
  if (p.support != config::ArmSupport::as_run) support = p.support;
  const double force[3] = {f.x, f.y, f.z};
  const double torque[3] = {0.0, 0.0, 0.0};
  const bool left = p.side == config::BodySide::left;
  const auto at_com_of = [&](int body) {
    mj_applyFT(engine_.model, engine_.data, force, torque, engine_.data->xipos + 3 * body, body, q);
  };
  switch (p.site) {
    case config::PerturbationSite::thorax: at_com_of(hat_body_); break;
    case config::PerturbationSite::pelvis: at_com_of(pelvis_body_); break;
    case config::PerturbationSite::femur: at_com_of(left ? thigh_body_[1] : thigh_body_[0]); break;
    case config::PerturbationSite::shank: at_com_of(left ? shank_body_[1] : shank_body_[0]); break;
    case config::PerturbationSite::com: {
      // At the system's centre of mass: each segment gets its share by mass at its own centre
      // of mass, which sums to the force at the system's with no moment about it.
      const double total = segments_.total_mass_kg();
      for (int b = 1; b < engine_.model->nbody; ++b) {
        const double share = engine_.model->body_mass[b] / total;
        const double part[3] = {f.x * share, f.y * share, f.z * share};
        mj_applyFT(engine_.model, engine_.data, part, torque, engine_.data->xipos + 3 * b, b, q);
      }
      break;
    }
    case config::PerturbationSite::shoulder: {
      const Vec3 s = shoulder_point(left ? 1.0 : -1.0);
      const double point[3] = {s.x, s.y, s.z};
      mj_applyFT(engine_.model, engine_.data, force, torque, point, hat_body_, q);
      break;
    }
  }
}

void MujocoSubject::read_ground() {
  const std::array<Vec2, 2> centre{profile_.plates.right_center_m, profile_.plates.left_center_m};
  double fz = 0.0, x = 0.0, y = 0.0;
  for (std::size_t s = 0; s < 2; ++s) {
    foot_wrench_[s] = engine_.weld_wrench().on_foot(engine_.model, engine_.data, weld_id_[s], centre[s]);
    const Wrench& w = foot_wrench_[s];
    fz += w.fz;
    x += centre[s].x * w.fz - w.my;
    y += centre[s].y * w.fz + w.mx;
  }
  // Seed 001 eq 1-2 in the design frame, on the true wrenches.
  if (fz > 1e-6) cop_m_ = {x / fz, y / fz};
}

bool MujocoSubject::check_engine(Nanos t) {
  std::string problem;
  for (const auto& [warning, what] : kFatalWarnings) {
    if (engine_.data->warning[warning].number > 0) {
      problem = std::string(what) + " (" + mujoco::last_engine_message() + ")";
      break;
    }
  }
  if (problem.empty()) {
    for (int i = 0; i < engine_.model->nq && problem.empty(); ++i) {
      if (!std::isfinite(engine_.data->qpos[i])) problem = "the state is not finite";
    }
    for (int i = 0; i < engine_.model->nv && problem.empty(); ++i) {
      if (!std::isfinite(engine_.data->qvel[i])) problem = "the state is not finite";
    }
  }
  if (problem.empty()) {
    for (int i = 0; i < engine_.data->nefc; ++i) {
      if (engine_.data->efc_type[i] == mjCNSTR_EQUALITY && i % 6 < 3 &&
          std::abs(engine_.data->efc_pos[i]) > kWeldDriftLimitM) {
        problem = "a foot's weld drifted " + fixed(std::abs(engine_.data->efc_pos[i]) * 1000.0, 1) +
                  " mm (constraint error growing)";
        break;
      }
    }
  }
  if (problem.empty()) return false;
  engine_fault_ = "MuJoCo: " + problem + " at t = " + fixed(to_seconds(t), 3) + " s";
  fall(t, "engine: " + *engine_fault_);
  return true;
}

std::vector<Vec2> MujocoSubject::sole_polygon(std::size_t side) const {
  const Vec2 c = side == kL ? profile_.plates.left_center_m : profile_.plates.right_center_m;
  const double back = c.x - segments_.heel_behind_ankle;
  const double front = back + segments_.foot_length;
  const double half = 0.5 * segments_.foot_width;
  return {{back, c.y - half}, {front, c.y - half}, {front, c.y + half}, {back, c.y + half}};
}

void MujocoSubject::check_falls(Nanos t) {
  if (phase_ != SubjectPhase::standing) return;
  const double deg = 180.0 / std::numbers::pi;
  const Vec3 c = com();
  if (!inside_polygon(base_of_support_m_, {c.x, c.y})) {
    fall(t, "centre of mass outside the base of support at (" +
                std::to_string(std::lround(m_to_mm(c.x))) + ", " +
                std::to_string(std::lround(m_to_mm(c.y))) + ") mm");
    return;
  }
  const double lean = -0.5 * (hinge_angle(Hinge::r_ankle_plantarflexion) +
                              hinge_angle(Hinge::l_ankle_plantarflexion));
  if (std::abs(lean) > fall::kAnkleLimitRad) {
    fall(t, "ankle beyond 20 deg (leg lean " + std::to_string(std::lround(lean * deg)) + " deg)");
    return;
  }
  if (std::abs(trunk_pitch()) > fall::kTrunkLimitRad) {
    fall(t, std::string(trunk_pitch() > 0 ? "trunk flexion" : "trunk extension") +
                " beyond 45 deg (hips collapsed)");
    return;
  }
  const std::array<Vec2, 2> centre{profile_.plates.right_center_m, profile_.plates.left_center_m};
  for (std::size_t s = 0; s < 2; ++s) {
    const char* name = s == kL ? "left" : "right";
    if (hinge_angle(kLeg[s].knee) > kKneeCollapseRad) {
      fall(t, std::string("knee collapse: ") + name +
                  " knee flexed past 15 deg (knee extensors too weak to lock it)");
      return;
    }
    const Wrench& w = foot_wrench_[s];
    if (w.fz <= 0.0) {
      fall(t, std::string(name) + " foot lifted off its plate");
      return;
    }
    const Vec2 cop{centre[s].x - w.my / w.fz, centre[s].y + w.mx / w.fz};
    if (!inside_polygon(sole_polygon(s), cop)) {
      fall(t, std::string(name) + " foot tipped: its CoP (" +
                  std::to_string(std::lround(m_to_mm(cop.x))) + ", " +
                  std::to_string(std::lround(m_to_mm(cop.y))) + ") mm left the sole");
      return;
    }
  }
}

void MujocoSubject::fall(Nanos t, std::string reason) {
  if (!truth_.fallen) {
    truth_.fallen = true;
    truth_.fell_at = t;
    truth_.fall_reason = std::move(reason);
  }
  // Caught by the harness: frozen where it fell, 10 % of body weight on each foot, hands off.
  StaticPose caught = phase_ == SubjectPhase::standing ? dynamic_pose() : shown_;
  for (Wrench& w : caught.foot) w = Wrench{0.0, 0.0, 0.1 * segments_.weight_n(), 0.0, 0.0, 0.0};
  caught.walker = {};
  phase_ = SubjectPhase::fallen;
  show(caught);
  update_truth();
}

}  // namespace stance::sim
