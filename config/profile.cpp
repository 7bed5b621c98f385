#include "config/profile.hpp"

#include <cmath>
#include <stdexcept>

#include "core/units.hpp"

namespace stance::config {

std::string to_string(MuscleFunction f) {
  switch (f) {
    case MuscleFunction::postural: return "postural";
    case MuscleFunction::controlled: return "controlled";
  }
  return "?";
}

std::string to_string(Plane p) {
  switch (p) {
    case Plane::ap: return "ap";
    case Plane::ml: return "ml";
  }
  return "?";
}

std::string to_string(Electrode e) {
  switch (e) {
    case Electrode::intramuscular: return "intramuscular";
    case Electrode::epimysial: return "epimysial";
    case Electrode::nerve_cuff: return "nerve_cuff";
    case Electrode::surface: return "surface";
  }
  return "?";
}

std::string to_string(CopFilter f) {
  switch (f) {
    case CopFilter::none: return "none";
    case CopFilter::butterworth3_10hz: return "butterworth3_10hz";
  }
  return "?";
}

std::string to_string(ControllerMode m) {
  switch (m) {
    case ControllerMode::cop: return "cop";
    case ControllerMode::joint: return "joint";
  }
  return "?";
}

std::optional<ControllerMode> parse_controller_mode(std::string_view s) {
  if (s == "cop") return ControllerMode::cop;
  if (s == "joint") return ControllerMode::joint;
  return std::nullopt;
}

bool within_shannon_limit(double charge_uc, double area_mm2, double k) {
  if (!std::isfinite(charge_uc) || !std::isfinite(area_mm2) || !(area_mm2 > 0.0)) return false;
  if (charge_uc <= 0.0) return true;  // no charge, no density: nothing to limit
  const double density_uc_per_cm2 = charge_uc / (area_mm2 / 100.0);  // 100 mm^2 = 1 cm^2
  return std::log10(density_uc_per_cm2) + std::log10(charge_uc) <= k;
}

double Subject::weight_n() const { return mass_kg * kGravity; }

const Posture* Profile::find_posture(const std::string& name) const {
  for (const Posture& p : postures) {
    if (p.name == name) return &p;
  }
  return nullptr;
}

const Muscle* Profile::find_muscle(const std::string& name) const {
  for (const Muscle& m : muscles) {
    if (m.name == name) return &m;
  }
  return nullptr;
}

std::size_t Profile::erect_index() const {
  for (std::size_t i = 0; i < postures.size(); ++i) {
    if (postures[i].name == "erect") return i;
  }
  // The loader rejects a profile without "erect"; only a hand-built Profile can get here.
  throw std::logic_error("profile " + subject.name + " has no \"erect\" posture");
}

}  // namespace stance::config
