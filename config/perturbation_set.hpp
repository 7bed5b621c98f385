#pragma once
// A set of perturbations for the simulated subject, read from a versioned TOML file
// (config/perturbations/<name>.toml, format 1): grid blocks of force pulses and a list of
// sinusoidal loads, expanded to one deterministic, ordered list with an id per perturbation.
// The set is seed 000's (000_cc065218b069bf0a.txt §II.G, §II.I): force pulses at a segment's
// COM or the system COM, and the one-arm task's sinusoidal shoulder load. Bad input is a
// ConfigError naming the file, key, value and rule, every problem at once, as for profiles.
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "core/geometry.hpp"

namespace stance::config {

enum class PerturbationKind { pulse, sinusoid };

// Where the force acts: the COM of a segment (seed 000 §II.G), the system COM, or a shoulder
// (the upper-extremity model's point of action, §II.E, §II.I).
enum class PerturbationSite { thorax, pelvis, femur, shank, com, shoulder };

// femur, shank and shoulder are on one side; thorax, pelvis and com have none.
enum class BodySide { none, left, right };

// Which arms support the subject during the perturbation. as_run: whatever the run chooses
// (seed 000 ran every pulse with two-arm and with one-arm support, §II.I); right_arm: only the
// right shoulder's controller acts (the one-arm task of §II.I).
enum class ArmSupport { as_run, right_arm, left_arm, two_arm };

// One sinusoidal force component: offset_n + amplitude_n * sin(2 pi frequency_hz t) along
// `direction`, t from the start of the load.
struct SinusoidComponent {
  std::string direction_name;  // forward, backward, left, right, up, down
  Vec3 direction;              // unit vector, design frame (x anterior, y left, z up)
  double amplitude_n = 0.0;
  double offset_n = 0.0;
  double frequency_hz = 0.0;
};

struct Perturbation {
  std::string id;  // unique in its set; names every factor, e.g.
                   // "segment-and-com/femur-left/forward/7.5pct/125ms"
  PerturbationKind kind = PerturbationKind::pulse;
  PerturbationSite site = PerturbationSite::com;
  BodySide side = BodySide::none;
  ArmSupport support = ArmSupport::as_run;
  double duration_s = 0.0;  // pulse width, or how long the sinusoidal load lasts
  // Pulse only: a constant force of magnitude_fraction_bw x body weight along direction for
  // duration_s (seed 000 gives no rise time: a rectangular pulse).
  std::string direction_name;
  Vec3 direction;
  double magnitude_fraction_bw = 0.0;
  // Sinusoid only.
  std::vector<SinusoidComponent> components;
};

struct PerturbationSet {
  std::string source_file;
  int format = 0;
  double recovery_s = 0.0;  // recorded after each perturbation ends (seed 000 §II.G: 0.5 s)
  std::vector<Perturbation> perturbations;  // the expanded list, in file order

  std::size_t count(PerturbationKind kind) const;
  const Perturbation* find(const std::string& id) const;  // nullptr if absent
};

// The one format this loader reads; a file says which it is written in.
inline constexpr int kPerturbationFormat = 1;

// Throws ConfigError (config/load.hpp) listing every problem.
PerturbationSet load_perturbation_set(const std::filesystem::path& file);

// `name_or_path` is a set name ("seed000", looked up in <config dir>/perturbations/) or a path.
std::filesystem::path resolve_perturbation_set_path(const std::string& name_or_path);
PerturbationSet load_perturbation_set_by_name(const std::string& name_or_path);

// The force the perturbation applies at time t_s after its start, N, design frame; zero
// outside [0, duration_s). body_weight_n scales pulses (sinusoids are in newtons).
Vec3 perturbation_force_n(const Perturbation& p, double t_s, double body_weight_n);

std::string to_string(PerturbationKind kind);
std::string to_string(PerturbationSite site);
std::string to_string(BodySide side);
std::string to_string(ArmSupport support);

}  // namespace stance::config
