#pragma once
// What every simulated subject offers the simulated drivers, the session and the fault
// injection (design.md "Simulated subject"): rung 1, the two-plane model (sim/world.hpp), and
// rung 2, the 3-D musculoskeletal model on MuJoCo (sim/mujoco/mujoco_subject.hpp). The
// drivers, the control loop, the supervisor and the interlock see only this, so they cannot
// know which rung runs.
//
// Contract (both rungs): the caller advances virtual time with advance_to(t); the physics runs
// at its own fixed rate. Sit-to-stand and stand-to-sit are transfers staff watch; nothing can
// fall while seated or in a transfer. A fall is caught by the harness (seed 001 §2.6). Truth
// is for evaluation only.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "config/perturbation_set.hpp"
#include "config/profile.hpp"
#include "core/geometry.hpp"
#include "core/pull.hpp"
#include "core/sensors.hpp"
#include "core/stimulation.hpp"
#include "core/time.hpp"
#include "safety/safe_stim_command.hpp"
#include "sim/muscle.hpp"

namespace stance::sim {

// Which simulated subject runs (design.md's rungs). `two_plane` is the default and the fast one.
enum class SubjectModel : std::uint8_t { two_plane, three_d };
std::string_view to_string(SubjectModel m);
// "two-plane" or "3d"; std::nullopt for anything else.
std::optional<SubjectModel> parse_subject_model(std::string_view text);

struct SimOptions {
  std::uint64_t seed = 1;
  bool walker = true;    // false: no arms on a walker at all
  bool fatigue = false;  // muscle fatigue (MuscleParams)
  double physics_rate_hz = 1000.0;
  double sensor_noise_scale = 1.0;    // 0 turns sensor noise off
  double postural_noise_scale = 1.0;  // 0 turns the internal postural disturbance off
  SubjectModel model = SubjectModel::two_plane;
  // Which arms hold the walker (seed 000 §II.E, §II.I): both (the default), or the right or
  // left one alone (rung 2 only: rung 1 lumps both arms into one sagittal and one coronal
  // force). A perturbation that names its own support overrides this while it plays.
  config::ArmSupport arm_support = config::ArmSupport::two_arm;
};

// The physics step for the options; throws std::invalid_argument for a physics rate outside
// 200 Hz - 100 kHz or a noise scale that is negative or not finite.
Nanos physics_step_of(const SimOptions& options);
// What both rungs need of a profile (a base of support of >= 3 vertices, the left plate left
// of the right); throws std::invalid_argument naming it.
void check_subject_profile(const config::Profile& profile);

enum class SubjectPhase : std::uint8_t { seated, rising, standing, lowering, fallen };
std::string_view to_string(SubjectPhase p);

struct Truth {
  Vec3 com_m{};         // whole-body centre of mass, design frame
  Vec2 com_ground_m{};  // its ground projection
  double ankle_pitch_rad = 0.0;  // leg lean forward from vertical (= ankle dorsiflexion)
  double hip_pitch_rad = 0.0;    // hip flexion (HAT relative to the legs)
  double coronal_rad = 0.0;      // sideways sway of the legs, left positive
  bool seated = true;            // in the chair or in a transfer: nothing can fall
  bool fallen = false;           // latched: the first fall of this subject
  Nanos fell_at = 0;
  std::string fall_reason;

  SubjectPhase phase = SubjectPhase::seated;
  double trunk_pitch_rad = 0.0;                // HAT pitch from vertical, forward positive
  double knee_flexion_left_rad = 0.0, knee_flexion_right_rad = 0.0;
  double hip_abduction_left_rad = 0.0, hip_abduction_right_rad = 0.0;
  Vec3 shoulder_m{};         // midpoint of the shoulders (where the walker's force acts)
  Vec2 cop_m{};              // noise-free whole-body CoP on the plates
  double plates_fz_n = 0.0;  // noise-free vertical load on both plates
  Vec3 walker_force_n{};     // resultant the walker exerts on the subject
  Vec2 pull_force_n{};       // the actuator's force on the subject
};

// Fall limits both rungs use; the reasons are the strings in Truth::fall_reason.
namespace fall {
constexpr double kAnkleLimitRad = 0.349;  // 20 deg of leg lean either way
constexpr double kTrunkLimitRad = 0.785;  // 45 deg of HAT pitch either way
}  // namespace fall

class Subject {
 public:
  virtual ~Subject() = default;

  virtual SubjectModel model() const = 0;

  // Integrates at the physics rate up to t (no-op if t <= now()): one step() per physics step
  // that ends at or before t. One loop for both rungs; what a step does is each rung's own.
  void advance_to(Nanos t);
  Nanos now() const { return now_; }
  Nanos physics_step() const { return dt_ns_; }

  // Sit-to-stand over `duration` from `now`; a no-op when already rising or standing. Throws
  // std::invalid_argument for duration <= 0 and std::logic_error after a fall.
  virtual void begin_rise(Nanos now, Nanos duration) = 0;
  // Stand-to-sit over `duration`: the chair catches the subject. A no-op when seated.
  virtual void begin_sit(Nanos now, Nanos duration) = 0;

  // The display's target (blue circle), design frame, mm: the subject's arms follow it.
  // Throws std::invalid_argument (and changes nothing) for a target that is not finite.
  void set_posture_target_mm(Vec2 target_mm);
  Vec2 posture_target_mm() const { return target_mm_; }

  // What the stimulator delivers, effective after the electromechanical delay. Throws
  // std::invalid_argument (and changes nothing) for a channel the profile does not have or a
  // negative / non-finite value.
  virtual void apply_stimulation(const std::vector<safety::ChannelCommand>& channels) = 0;

  // Starts a pull at now(); false while one is playing. Throws like PullActuator::start.
  virtual bool start_pull(const PullProfile& pull) = 0;

  // Sensor samples at now(): stamp = now(); the sequence number increases with each new
  // sample and repeats (with the same values) when asked twice at the same time.
  virtual ForcePlateSample plates() = 0;
  virtual WalkerSample walker() = 0;
  virtual JointSample joints() = 0;
  virtual ActuatorStatus actuator() = 0;
  StimulatorStatus stimulator_status() {
    StimulatorStatus s;
    read_stimulator_status(s);
    return s;
  }
  // The same into `status`, reusing its channel storage.
  virtual void read_stimulator_status(StimulatorStatus& status) = 0;

  // Set when the physics engine reported an error or its state stopped being finite: the
  // subject is then held by the harness and the simulated sensors report this as their
  // error (a fault of the simulated subject, not a crash). Rung 1 never sets it.
  virtual const std::optional<std::string>& engine_fault() const = 0;

  // The engine's model as text, for a run's provenance (rung 2: the MJCF generated from the
  // profile); empty for rung 1, whose model is the code at this version.
  virtual std::string engine_model() const { return {}; }

  virtual const Truth& truth() const = 0;
  double walker_force_n() const;  // magnitude of the walker's resultant
  virtual const config::Profile& profile() const = 0;
  virtual const MuscleBank& muscles() const = 0;

 protected:
  // The physics step (physics_step_of(options)); a copy continues the same clock.
  explicit Subject(Nanos physics_step) : dt_ns_(physics_step) {}
  Subject(const Subject&) = default;
  Subject& operator=(const Subject&) = delete;

  // One physics step that ends at t (= physics_time_, already advanced), called by advance_to.
  virtual void step(Nanos t) = 0;

  // What both rungs keep alike, so advance_to, the target and the walker's magnitude have one
  // implementation.
  Nanos dt_ns_;              // the physics step
  Nanos now_ = 0;            // the latest t advance_to was given
  Nanos physics_time_ = 0;   // the end of the last physics step (<= now_)
  Vec2 target_mm_{};         // the display's target
  Vec3 walker_force_{};      // the walker's resultant on the subject now (N)
};

}  // namespace stance::sim
