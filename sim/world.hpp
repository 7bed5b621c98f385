#pragma once
// The simulated subject (design.md "Simulated subject", rung 1: the two-plane model): a
// person with thoracic SCI standing with stimulated muscles and a walker, on two force
// plates, in a perturbation frame. The caller advances virtual time with advance_to(t); the
// physics runs at its own fixed rate (SimOptions::physics_rate_hz, 1 kHz by default),
// independent of the control rate, with semi-implicit (symplectic) Euler: velocities first
// from the accelerations at the start of the step, then positions from the new velocities.
//
// Sit-to-stand is kinematic (the two-plane model has no chair-rise phase): begin_rise() moves
// the body from the chair to the standing posture the stimulation can hold (solved statically
// with the walker's steady load, as staff watch a transfer) and then releases the balance
// dynamics; begin_sit() lowers it back into the chair. Nothing can fall while seated or in a
// transfer. A fall (see Truth) is caught by the harness (seed 001 §2.6: fall-protection
// harness): the body is frozen where it fell, the feet keep 10 % of body weight each and the
// hands let go of the walker.
//
// Truth is ground truth for evaluation only: controllers see the drivers (sim_drivers.hpp).
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "config/profile.hpp"
#include "core/geometry.hpp"
#include "core/pull.hpp"
#include "core/sensors.hpp"
#include "core/stimulation.hpp"
#include "core/time.hpp"
#include "safety/safe_stim_command.hpp"
#include "sim/actuator.hpp"
#include "sim/anthropometry.hpp"
#include "sim/body_pose.hpp"
#include "sim/coronal.hpp"
#include "sim/ground_reaction.hpp"
#include "sim/joint_moments.hpp"
#include "sim/joint_sensor_delay.hpp"
#include "sim/knee.hpp"
#include "sim/muscle.hpp"
#include "sim/noise.hpp"
#include "sim/sagittal.hpp"
#include "sim/subject.hpp"
#include "sim/subject_sensors.hpp"
#include "sim/upper_extremity.hpp"

namespace stance::sim {

class World final : public Subject {
 public:
  // Copies the profile. Throws std::invalid_argument naming what is wrong with the profile or
  // the options (physics rate outside 200 Hz - 100 kHz, noise scales < 0, subject, muscles,
  // plates or base of support unusable).
  World(const config::Profile& profile, const SimOptions& options);
  World(World&&) = delete;
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  // Integrates at the physics rate up to t (no-op if t <= now()).
  SubjectModel model() const override { return SubjectModel::two_plane; }

  // Sit-to-stand over `duration` from `now` (the world is advanced to `now` first). From
  // seated, or from a transfer to the chair that is still under way; a no-op when already
  // rising or standing. Throws std::invalid_argument for duration <= 0 and std::logic_error
  // after a fall (begin_sit first: staff put the subject back in the chair).
  void begin_rise(Nanos now, Nanos duration) override;
  // Stand-to-sit over `duration`: the chair catches the subject. From standing, rising or
  // fallen; restarts from the current pose when already lowering; a no-op when seated.
  void begin_sit(Nanos now, Nanos duration) override;

  // The posture's CoP target (the display's blue circle), design frame, mm: the walker
  // reference and the standing posture follow it.

  // What the stimulator delivers, effective after the electromechanical delay. Channels not
  // named keep their last output. Throws std::invalid_argument (and changes nothing) for a
  // channel the profile does not have or a negative / non-finite value.
  void apply_stimulation(const std::vector<safety::ChannelCommand>& channels) override;

  // Starts a pull at now(); false while one is playing. Throws like PullActuator::start.
  bool start_pull(const PullProfile& pull) override;

  // Sensor samples at now(): stamp = now(); the sequence number increases with each new
  // sample and repeats (with the same values) when asked twice at the same time.
  ForcePlateSample plates() override;
  WalkerSample walker() override;
  JointSample joints() override;
  ActuatorStatus actuator() override;
  // The same into `status`, reusing its channel storage (the simulated driver's read, every
  // control tick).
  void read_stimulator_status(StimulatorStatus& status) override;
  const std::optional<std::string>& engine_fault() const override { return no_engine_fault_; }

  const Truth& truth() const override { return truth_; }
  const config::Profile& profile() const override { return profile_; }
  const MuscleBank& muscles() const override { return muscles_; }
  const Anthropometry& body() const { return body_; }
  const SagittalState& sagittal_state() const { return sag_; }
  const CoronalState& coronal_state() const { return cor_; }
  const UpperExtremity& upper_extremity() const { return ue_; }
  const GroundReaction& ground_reaction() const { return ground_; }

 private:
  struct Dynamics;

  void step(Nanos t) override { step(t, dt_s_); }
  void step(Nanos t, double dt);
  void step_standing(Nanos t, double dt);
  void step_transfer(Nanos t);
  Dynamics evaluate(const SagittalState& sag, const CoronalState& cor,
                    const std::array<KneeState, 2>& knees, Vec3 walker_force, Vec2 pull_force,
                    double ankle_noise, double hip_noise, double coronal_noise) const;
  void check_falls(Nanos t);
  void fall(Nanos t, std::string reason);
  void release();
  BodyPose seated_pose() const;
  BodyPose current_pose() const;  // of the standing or fallen body
  BodyPose pose_of(const SagittalState& sag, const CoronalState& cor, Vec3 walker_force) const;
  // pose_of without its ground reaction (left default): angles, centre of mass, shoulders.
  BodyPose kinematic_pose(const SagittalState& sag, const CoronalState& cor,
                          Vec3 walker_force) const;
  // The standing posture the current stimulation holds with the CoP on the target (or as close
  // as the subject gets it) and the arms carrying their steady load (returned in walker_hold).
  // scan_steps: arm forces tried per side of zero when the target cannot be met exactly
  // (fine for the posture the subject settles in; coarse for the re-solves during a rise,
  // which only steer a kinematic blend and must stay cheap: stance-devsim runs them in real
  // time, on an emulated CPU in the VM test).
  static constexpr int kFineScanSteps = 20;
  static constexpr int kCoarseScanSteps = 4;
  BodyPose solve_standing_pose(Vec2& walker_hold, int scan_steps = kFineScanSteps) const;
  struct WalkerErrors {
    Vec2 error, rate, cop;
  };
  WalkerErrors walker_errors(const SagittalState& sag, const CoronalState& cor) const;
  void update_reference();  // re-solves the reference posture when the target has moved
  Vec3 whole_body_com(const SagittalState& sag, const CoronalState& cor) const;
  Vec3 shoulder_position(const SagittalState& sag, const CoronalState& cor) const;
  void update_truth();
  JointState true_joints() const;  // the 9 sensed DOF now, noise-free, undelayed

  config::Profile profile_;
  std::optional<std::string> no_engine_fault_;  // the two-plane model has no engine to fail
  SimOptions options_;
  Anthropometry body_;
  double dt_s_ = 0.0;

  MuscleBank muscles_;
  SagittalModel sag_model_;
  CoronalModel cor_model_;
  KneeModel knee_model_;
  UpperExtremity ue_;
  PullActuator actuator_;
  std::vector<Vec2> base_of_support_m_;

  SubjectPhase phase_ = SubjectPhase::seated;
  SagittalState sag_{};
  CoronalState cor_{};
  std::array<KneeState, 2> knees_{};  // index Side
  Transfer transfer_{};
  BodyPose pose_{};  // shown while not standing (seated, transfers, caught by the harness)

  // The walker's reference: the whole-body centre of mass (ground projection) of the posture
  // solved for solved_target_mm_, and the subject's lagging version of it.
  Vec2 solved_target_mm_{};
  Vec2 com_reference_m_{};
  Vec2 com_reference_filtered_m_{};
  // The CoP the subject holds with the display: the target, or as close as that posture gets.
  Vec2 cop_reference_m_{};
  Vec2 cop_reference_filtered_m_{};
  // 1 - exp(-dt / target_follow_s) for the last step's dt (fixed step: computed once).
  double follow_dt_s_ = -1.0;
  double follow_ = 0.0;
  PosturalNoise ankle_noise_, hip_noise_, coronal_noise_;
  Rng sensor_rng_;
  JointSensorDelay joint_delay_;

  GroundReaction ground_{};
  Vec2 pull_force_{};
  Truth truth_{};

  SampleClock plate_state_, walker_state_, joint_state_;
  ForcePlateSample plate_sample_{};
  WalkerSample walker_sample_{};
  JointSample joint_sample_{};
};

}  // namespace stance::sim
