#pragma once
// Rung 2 of design.md's "Simulated subject": the 3-D musculoskeletal model of seed 000
// (000_cc065218b069bf0a.txt) §II.A on MuJoCo, behind the same sim::Subject interface as rung 1
// (sim/world.hpp), so that the drivers, the loop, the supervisor and the interlock cannot tell
// which rung runs.
//
// What is shared with rung 1, so the rungs differ in their mechanics only: the muscles
// (sim/muscle.hpp: PW -> delay -> recruitment -> activation, fatigue), the per-muscle,
// per-DOF peak moments and moment-angle / moment-velocity factors (sim/muscle_table.cpp, on
// seed 000 Table I), the passive SCI joint moments (sim/joint_moments.hpp), the arms on the
// walker (sim/upper_extremity.hpp, seed 000 §II.E), the belt pull (sim/actuator.hpp), the
// postural and sensor noise (sim/subject_noise.hpp).
//
// What is its own: nine rigid segments from de Leva 1996 (segment_parameters.hpp), 15 hinges
// (mjcf_model.hpp), each foot welded to its plate, Euler at the physics rate. Each physics
// step is mj_step1 (kinematics and velocities of the present state), then the muscle, passive,
// arm, pull and noise forces for that state, then mj_step2 (dynamics, constraint forces,
// integration). The plates read the welds' constraint forces (foot_wrench.hpp): in MuJoCo
// 2.2.2 a weld's moment read through sensors or cfrc_ext is twice the truth.
//
// Sit-to-stand and stand-to-sit are kinematic, as in rung 1: seated, the plates carry the feet
// and part of the shanks (20 % of body weight); a rise blends the reported pose toward the
// posture the stimulation holds and then releases the dynamics from it. That posture is found
// by a copy of the subject standing for kReleaseSettleS with the muscles as they are; the
// copy is advanced kSettlePace of its steps per physics step of the rise, so the work is
// spread over the rise's ticks and no advance_to does more than a bounded number of engine
// steps (engine_steps()). A fall is caught by the harness as in rung 1.
//
// Engine trouble (a MuJoCo warning, a state that is no longer finite) freezes the subject in
// the harness and sets engine_fault(): the simulated sensors then report it as their error.
#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "config/perturbation_set.hpp"
#include "config/profile.hpp"
#include "sim/actuator.hpp"
#include "sim/muscle.hpp"
#include "sim/mujoco/arm_scaled_moments.hpp"
#include "sim/mujoco/engine.hpp"
#include "sim/mujoco/mjcf_model.hpp"
#include "sim/mujoco/segment_parameters.hpp"
#include "sim/joint_sensor_delay.hpp"
#include "sim/noise.hpp"
#include "sim/subject.hpp"
#include "sim/subject_sensors.hpp"
#include "sim/upper_extremity.hpp"

struct mjModel_;
struct mjData_;

namespace stance::sim {

class MujocoSubject final : public Subject {
 public:
  // Throws std::invalid_argument naming the profile key or option that the 3-D model cannot
  // build from (see segment_parameters_from; a muscle without a model group; the physics rate
  // and noise scales as rung 1), or the engine's message if MuJoCo refuses the generated model.
  MujocoSubject(const config::Profile& profile, const SimOptions& options);
  ~MujocoSubject() override;
  MujocoSubject& operator=(const MujocoSubject&) = delete;

  // A copy that continues from this subject's present state, bit for bit, independently
  // (the engine's data copied with mj_copyData, every muscle, arm, noise and sensor state
  // copied): a settled snapshot to start perturbations from.
  std::unique_ptr<MujocoSubject> snapshot() const;

  SubjectModel model() const override { return SubjectModel::three_d; }
  void begin_rise(Nanos now, Nanos duration) override;
  void begin_sit(Nanos now, Nanos duration) override;
  void apply_stimulation(const std::vector<safety::ChannelCommand>& channels) override;
  bool start_pull(const PullProfile& pull) override;
  ForcePlateSample plates() override;
  WalkerSample walker() override;
  JointSample joints() override;
  ActuatorStatus actuator() override;
  void read_stimulator_status(StimulatorStatus& status) override;
  const std::optional<std::string>& engine_fault() const override { return engine_fault_; }
  // Engine steps taken since construction by this subject and by the copies its rises settle
  // (the welds' load-taking steps at a release included): the work advance_to does, counted
  // in steps so that tests can bound it without timing anything.
  std::uint64_t engine_steps() const { return engine_steps_; }
  std::string engine_model() const override { return mjcf_; }
  const Truth& truth() const override { return truth_; }
  const config::Profile& profile() const override { return profile_; }
  const MuscleBank& muscles() const override { return muscles_; }

  // Seed 000's perturbations (config/perturbation_set.hpp; §II.G, §II.I), starting at now():
  // a force pulse at a segment's centre of mass (thorax = the head-arms-trunk's, pelvis,
  // femur, shank of one side) or at the system's (spread over every segment by mass, so it
  // turns nothing), or the one-arm task's sinusoidal load at one shoulder. While it plays,
  // the arms support as the perturbation says (right_arm / left_arm: the arm model's force
  // at that shoulder only, half of it: the model lumps two arms). False while another plays
  // or while not standing. Throws std::invalid_argument for a site without its side.
  bool start_perturbation(const config::Perturbation& perturbation);
  bool perturbation_playing() const;

  // For the model's own tests and for starting perturbations from a settled state.
  const mujoco::SegmentParameters& segments() const { return segments_; }
  const mjModel_* engine_model_ptr() const { return engine_.model; }
  const mjData_* engine_data() const { return engine_.data; }
  // The engine's state, writable, for simulated engine faults (tests, fault injection): what
  // is written is seen by the next physics step's checks.
  mjData_* engine_data_for_fault_injection() { return engine_.data; }
  // Per hinge (mjcf_model.hpp order): angle and rate of the last step's state, and the muscle
  // moment the actuators applied.
  double hinge_angle(mujoco::Hinge h) const;
  double hinge_rate(mujoco::Hinge h) const;
  double muscle_moment(mujoco::Hinge h) const;
  // Each foot's wrench (index Side) from the welds, about its plate centre.
  const std::array<Wrench, 2>& foot_wrenches() const { return foot_wrench_; }

  // The sole polygon of one foot on its plate (design frame, m): a foot whose CoP leaves it
  // would tip, which a weld never lets happen, so it is checked as a fall.
  std::vector<Vec2> sole_polygon(std::size_t side) const;

 private:
  MujocoSubject(const MujocoSubject&) = default;  // snapshot()
  void step(Nanos t) override;
  void step_standing(Nanos t);
  void step_transfer(Nanos t);
  void apply_forces();     // muscles, passive moments, arms, pull, noise into the engine
  void apply_perturbation(double* qfrc, config::ArmSupport& support);
  void read_ground();      // plates from the welds' constraint forces
  bool check_engine(Nanos t);  // true (and fallen, engine_fault set) on engine trouble
  void check_falls(Nanos t);
  void fall(Nanos t, std::string reason);
  void release();
  void release_from_reference();
  void start_settle();
  void advance_settle(Nanos t);
  void update_truth();
  JointState true_joints() const;  // the 9 sensed DOF now, noise-free, undelayed
  Vec3 com() const;
  Vec3 shoulders() const;
  Vec3 shoulder_velocity() const;
  Vec3 shoulder_point(double side_sign) const;  // +1 left, -1 right shoulder joint centre
  double trunk_pitch() const;
  double trunk_pitch_rate() const;

  // What the sensors and the truth show while the body is not simulated (seated, in a
  // transfer, caught by the harness).
  struct StaticPose {
    std::array<double, kJointCount> angle{};  // core/sensors.hpp Joint order and signs
    std::array<Wrench, 2> foot{};             // index Side
    Vec3 com{}, shoulders{}, walker{};
  };
  StaticPose canonical_pose(double stand_fraction) const;  // seated 0 ... reference posture 1
  StaticPose dynamic_pose() const;                         // the simulated body as it is now
  static StaticPose blend(const StaticPose& a, const StaticPose& b, double s);
  void show(const StaticPose& pose);

  config::Profile profile_;
  SimOptions options_;
  mujoco::SegmentParameters segments_;
  std::array<int, mujoco::kHingeCount> qpos_adr_{}, dof_adr_{};
  int hat_body_ = -1, pelvis_body_ = -1, shoulder_site_ = -1;
  std::array<int, 2> foot_body_{}, thigh_body_{}, shank_body_{}, weld_id_{};  // index Side
  double waist_above_pelvis_ = 0.0;  // where the belt pulls (upright centre-of-mass height)

  double dt_s_ = 0.0;

  MuscleBank muscles_;
  mujoco::ArmScaledMoments muscle_arms_;  // the muscles' moment arms (Delp 1990), per action
  UpperExtremity ue_;
  PullActuator actuator_;
  PosturalNoise ankle_noise_, hip_noise_, coronal_noise_;
  Rng sensor_rng_;
  JointSensorDelay joint_delay_;
  std::string mjcf_;
  mujoco::Engine engine_;
  std::vector<Vec2> base_of_support_m_;

  SubjectPhase phase_ = SubjectPhase::seated;
  Nanos transfer_start_ = 0, transfer_duration_ = 0;
  StaticPose transfer_from_{}, shown_{};
  // The rise's settle (start_settle(), advance_settle()). `settling_`: a copy standing from the
  // reference posture with the muscles as they were when it started, `settle_steps_left_` of
  // its physics steps to go; owned by this subject alone (snapshot() copies it deeply).
  // `settled_`: the last copy that completed standing, the posture the rise ends in; shared,
  // never modified, so copies of this subject may share it. Null until a settle completes or
  // when the last one fell.
  std::shared_ptr<MujocoSubject> settling_;
  std::int64_t settle_steps_left_ = 0;
  std::shared_ptr<const MujocoSubject> settled_;
  std::uint64_t engine_steps_ = 0;
  Vec3 standing_com_{}, standing_shoulders_{};  // of the reference posture (qpos0)

  Vec2 target_at_release_mm_{};
  Vec3 shoulder_reference_{};  // the arms' reference: the shoulders of the reference posture

  std::array<double, mujoco::kHingeCount> muscle_moment_{};
  std::array<Wrench, 2> foot_wrench_{};  // index Side
  Vec2 cop_m_{};
  Vec2 pull_force_{};
  std::optional<config::Perturbation> perturbation_;  // playing since perturbation_start_
  Nanos perturbation_start_ = 0;
  std::optional<std::string> engine_fault_;
  Truth truth_{};

  SampleClock plate_state_, walker_state_, joint_state_;
  ForcePlateSample plate_sample_{};
  WalkerSample walker_sample_{};
  JointSample joint_sample_{};
};

}  // namespace stance::sim
