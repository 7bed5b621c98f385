#pragma once
// Profiles for the joint-feedback tests, built as structs (no TOML loader): seed 002 §IV's
// subject (66.7 kg, 1.72 m) with seed 000 Table I's 16 muscles (seed000.toml's set), each with
// a recruitment curve threshold 20 us -> saturation 250 us = p_max (S1's and S2's convention:
// seed 001 §2.4's p_max is where force stops rising).
#include <stdexcept>
#include <string>
#include <vector>

#include "config/profile.hpp"

namespace stance::control::testing {

inline config::Muscle joint_muscle(const std::string& name, int channel, int p_norm,
                                   config::Electrode electrode = config::Electrode::intramuscular) {
  config::Muscle m;
  m.name = name;
  m.channel = channel;
  m.function = config::MuscleFunction::postural;
  m.p_norm_us = p_norm;
  m.p_max_us = 250;
  m.amplitude_ma = 20.0;
  m.electrode = electrode;
  m.threshold_us = 20;
  m.saturation_us = 250;
  return m;
}

inline config::Profile seed002_subject_profile() {
  config::Profile p;
  p.subject.name = "seed002";
  p.subject.mass_kg = 66.7;
  p.subject.height_m = 1.72;
  p.control.rate_hz = 100.0;
  int ch = 1;
  for (const char* side : {"r_", "l_"}) {
    const std::string s = side;
    // GS on a tibial-nerve cuff: the group's whole 55 N m (core/muscle_strength.hpp).
    p.muscles.push_back(joint_muscle(s + "gs", ch++, 60, config::Electrode::nerve_cuff));
    p.muscles.push_back(joint_muscle(s + "ta", ch++, 40));
    p.muscles.push_back(joint_muscle(s + "va", ch++, 80));
    p.muscles.push_back(joint_muscle(s + "am", ch++, 50));
    p.muscles.push_back(joint_muscle(s + "gx", ch++, 70));
    p.muscles.push_back(joint_muscle(s + "gm", ch++, 30));
    p.muscles.push_back(joint_muscle(s + "sm", ch++, 50));
    p.muscles.push_back(joint_muscle(s + "le", ch++, 90));
  }
  p.postures = {config::Posture{"erect", 0.0, 0.0, 10.0}};
  return p;
}

inline std::size_t muscle_index(const config::Profile& p, const std::string& name) {
  for (std::size_t i = 0; i < p.muscles.size(); ++i) {
    if (p.muscles[i].name == name) return i;
  }
  throw std::out_of_range("test profile has no muscle " + name);
}

}  // namespace stance::control::testing
