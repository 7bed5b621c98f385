#pragma once
// A subject profile and the site limits, as loaded and validated from TOML. Plain data: the
// pure core (control/, states/, safety/) reads these and never sees TOML.
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/geometry.hpp"
#include "core/sensors.hpp"

namespace stance::config {

enum class MuscleFunction { postural, controlled };
enum class Plane { ap, ml };
enum class Electrode { intramuscular, epimysial, nerve_cuff, surface };
constexpr int kElectrodeTypeCount = 4;

struct Muscle {
  std::string name;  // <side>_<abbrev>[_<n>], e.g. r_gs, l_gx_2
  int channel = 0;
  MuscleFunction function = MuscleFunction::postural;
  std::optional<Plane> plane;  // controlled muscles only
  int direction = 0;           // +1 | -1, controlled muscles only (design.md's table)
  int p_norm_us = 0;           // erect baseline (seed 001 Table 2)
  int p_max_us = 0;
  std::optional<int> lean_p_norm_us;  // baseline in leaning postures (Table 2's brackets)
  double amplitude_ma = 0.0;          // constant per channel
  Electrode electrode = Electrode::intramuscular;
  std::optional<double> electrode_area_mm2;  // enables the Shannon charge-density check
  int threshold_us = 0;   // recruitment curve: no force below, full force at saturation
  int saturation_us = 0;
  // Multiplies the moments this electrode's muscle makes in the simulated subject (as
  // sim/muscle_table.cpp defines them): a model parameter that stance-design identify fits,
  // bounded by config/model_bounds.toml. 1 = seed 000 Table I's strength.
  double strength_scale = 1.0;
  // Lowest PW the interlock lets the joint controller send ([control] mode = "joint"):
  // seed 000 holds no muscle at a constant level, so a profile may go down to 0. Absent: the
  // muscle's p_norm_us, the CoP mode's closed-loop floor. In [0, p_norm_us].
  std::optional<int> joint_min_us;
  int joint_floor_us() const { return joint_min_us.value_or(p_norm_us); }
};

// The simulated subject's arms on the walker (sim/upper_extremity.hpp, seed 000 §II.E): free
// model parameters, data so that stance-design identify can fit them to a recording. The
// defaults are the values sim/upper_extremity.hpp documents and justifies; a profile without
// an [upper_extremity] table simulates exactly as before. Bounds: config/model_bounds.toml.
// The simulated joint sensors (goniometers / motion capture) of the 9 feedback DOF: white
// noise per sample and a pure delay (issue 13). Defaults: the noise rung 1 always had
// (0.2 deg, 1 deg/s) and no delay, so a profile without a [joint_sensors] table simulates as
// before. Ranges: noise 0-0.1 rad and 0-1 rad/s, delay 0-0.2 s.
struct JointSensorModel {
  double noise_rad = 0.0035;
  double noise_rad_s = 0.0175;
  double delay_s = 0.0;
  bool operator==(const JointSensorModel&) const = default;
};

struct UpperExtremityModel {
  double delay_s = 0.100;
  double kp_n_per_m = 327.0;
  double ki_n_per_m_s = 37.0;
  double kd_n_s_per_m = 100.0;
  double intrinsic_stiffness_n_per_m = 100.0;
  double intrinsic_damping_n_s_per_m = 40.0;
  double force_cap_bw = 0.30;
  bool operator==(const UpperExtremityModel&) const = default;
};

// Where a profile written by stance-design came from ([provenance]: the recording's SHA-256,
// what was fitted or tuned, the fit errors, the date, the command line). A record, not
// configuration: the keys are free and nothing reads them to run; check-config prints them.
struct Provenance {
  std::vector<std::pair<std::string, std::string>> entries;  // key, value rendered as TOML
};

// Seed 000's (000_cc065218b069bf0a.txt) static three-layer network as a network file holds it
// (config/joint_network_file.hpp has the format and the checksum): plain data that
// control/feedforward_network.hpp runs. Inputs are eq 4's PD sums for the 9 feedback DOF in
// core/sensors.hpp's Joint order (rad); outputs are muscle excitations (0-1), one per muscle.
struct JointNetworkOutput {
  std::string muscle;  // a [[muscle]] name of the profile
  int channel = 0;     // that muscle's stimulator channel, checked against the profile
  bool operator==(const JointNetworkOutput&) const = default;
};

struct JointNetwork {
  int format_version = 1;
  std::size_t inputs = 0, hidden = 0, outputs = 0;
  // Min-max normalisation to [-1, 1] (seed 000 §II.D), per input and per output; lo < hi.
  std::vector<double> input_lo, input_hi;
  std::vector<double> output_lo, output_hi;
  // Row-major: hidden_weights[h * inputs + i] weighs input i into hidden neuron h;
  // output_weights[o * hidden + h] weighs hidden neuron h into output o.
  std::vector<double> hidden_weights, hidden_biases;
  std::vector<double> output_weights, output_biases;
  // theta_R, the erect setpoint the network was trained about (seed 000 §II.B), rad.
  std::array<double, kJointCount> setpoint_rad{};
  std::vector<JointNetworkOutput> channels;  // one per output, in output order
  std::string sha256;       // of the numbers above (joint_network_sha256)
  std::string source_file;  // where it was loaded from
  bool operator==(const JointNetwork&) const = default;
};

// Which joint controller `joint` mode runs (issue 14): seed 000's ANN-PD or seed 002's PD with
// gravity compensation.
enum class JointLaw { ann_pd, pd_gravity };

inline const char* to_string(JointLaw law) {
  switch (law) {
    case JointLaw::ann_pd: return "ann_pd";
    case JointLaw::pd_gravity: return "pd_gravity";
  }
  return "unknown";
}

// [joint_feedback]: absent = no joint feedback configured.
struct JointFeedback {
  JointLaw law = JointLaw::ann_pd;
  // Seed 000 eq 4's gains per DOF in Joint order: kp unitless, kd in s; 0-20 (§II.H).
  // Used by ann_pd only.
  std::array<double, kJointCount> kp{}, kd{};
  std::string network;           // as written, relative to the profile's directory (ann_pd)
  std::optional<JointNetwork> network_data;  // loaded and checked at profile load (ann_pd)
  bool operator==(const JointFeedback&) const = default;
};

struct PidGains {
  double kp = 0.0;  // per mm of CoP error (seed 001 Table 3 with its x1e-3 applied)
  double kd = 0.0;
  double ki = 0.0;
  double n = 8.0;   // derivative filter constant, 2 <= N <= 20 (seed 001 §2.4)
};

enum class CopFilter { none, butterworth3_10hz };

// Which feedback controller the supervisor runs in closed loop (design.md "Controllers"):
// seed 001's CoP controller or a joint-feedback controller (seed 002 §IV.A PD + gravity).
enum class ControllerMode : std::uint8_t { cop, joint };

struct ControlSettings {
  double rate_hz = 100.0;
  double sit_to_stand_s = 3.0;   // design.md default ramp durations
  double stand_to_sit_s = 3.0;
  double posture_change_s = 2.0;
  CopFilter cop_filter = CopFilter::none;  // seed 002 §III filter, off by default
  ControllerMode mode = ControllerMode::cop;  // the controller a session starts with
  // Bumpless switch between controllers: the new one's share of the request rises linearly
  // from 0 to 1 over this time (issue 14). In (0, 10] s.
  double blend_s = 0.5;
};

struct Pulls {  // seed 001 §2.6.2, % body weight
  double fo_pct_bw = 0.0;
  double ba_pct_bw = 0.0;
  double ri_pct_bw = 0.0;
  double le_pct_bw = 0.0;
};

struct Posture {
  std::string name;  // "erect", "forward", "forward-right", "forward-left", ...
  double target_x_mm = 0.0;
  double target_y_mm = 0.0;
  double tolerance_mm = 10.0;
  bool leaning() const { return name != "erect"; }
};

struct Subject {
  std::string name;
  double mass_kg = 0.0;
  double height_m = 0.0;
  std::optional<int> age_years;
  std::optional<std::string> injury_level;  // e.g. "T5/T6"
  std::optional<std::string> ais;           // ASIA impairment scale grade
  double weight_n() const;                  // mass_kg * g
};

struct ForcePlatePlacement {  // centre of each plate's top surface, design frame, m
  Vec2 left_center_m{0.0, 0.11};
  Vec2 right_center_m{0.0, -0.11};
};

struct ElectrodeLimits {
  double amplitude_max_ma = 0.0;
  double charge_max_uc = 0.0;  // per phase
};

struct SiteLimits {
  int hardware_pw_max_us = 250;
  double pulse_frequency_hz = 20.0;
  double slew_limit_us_per_s = 0.0;
  double standing_time_limit_s = 0.0;
  ElectrodeLimits electrode[kElectrodeTypeCount]{};
  std::string source_file;
  const ElectrodeLimits& of(Electrode e) const { return electrode[static_cast<int>(e)]; }
};

struct Profile {
  Subject subject;
  ControlSettings control;
  PidGains gains_ap;
  PidGains gains_ml;
  Pulls pulls;
  std::vector<Vec2> base_of_support_mm;  // polygon, x, y in the design frame
  std::vector<Posture> postures;         // "erect" is always present
  std::vector<Muscle> muscles;
  ForcePlatePlacement plates;
  UpperExtremityModel upper_extremity;
  JointSensorModel joint_sensors;
  std::optional<JointFeedback> joint_feedback;  // [joint_feedback]; absent = none configured
  std::optional<Provenance> provenance;
  SiteLimits limits;  // the site limits, narrowed where the profile's [limits] says so
  std::string source_file;

  const Posture* find_posture(const std::string& name) const;
  const Muscle* find_muscle(const std::string& name) const;
  std::size_t erect_index() const;
};

std::string to_string(MuscleFunction f);
std::string to_string(Plane p);
std::string to_string(Electrode e);
std::string to_string(CopFilter f);
std::string to_string(ControllerMode m);  // "cop", "joint"
std::optional<ControllerMode> parse_controller_mode(std::string_view s);

// Charge per phase in µC of `amplitude_ma` for `pw_us`: mA x µs = nC.
constexpr double charge_per_phase_uc(double amplitude_ma, double pw_us) {
  return amplitude_ma * pw_us * 1e-3;
}

// Shannon (1992): safe while log10(D) + log10(Q) <= k with D in µC/cm² and Q in µC per
// phase; k = 1.85 is the limit the profile format names.
constexpr double kShannonK = 1.85;
bool within_shannon_limit(double charge_uc, double area_mm2, double k = kShannonK);

}  // namespace stance::config
