// config/subjects/seed000.toml, the reconstruction of seed 000's modelled subject
// (000_cc065218b069bf0a.txt): it loads through the ordinary entry point and holds Table I's 16
// channels at §II.F's "maximal" constant excitation.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <string>

#include "config/load.hpp"

namespace stance::config {
namespace {

namespace fs = std::filesystem;

const fs::path kConfigDir = fs::path(STANCE_SOURCE_DIR) / "config";

// Excitation from PW as the simulated subject's recruitment defines it (sim/muscle.hpp,
// recruitment_of; seed 000 §IV normalises threshold..maximal stimulation to 0..1).
double excitation(const Muscle& m, int pw_us) {
  const double e = static_cast<double>(pw_us - m.threshold_us) / (m.saturation_us - m.threshold_us);
  return std::clamp(e, 0.0, 1.0);
}

TEST(Seed000Profile, LoadsByNameAgainstTheShippedLimits) {
  const Profile p = load_profile_by_name("seed000");
  EXPECT_EQ(p.subject.name, "seed000");
  EXPECT_EQ(p.source_file, (kConfigDir / "subjects" / "seed000.toml").string());
  EXPECT_EQ(p.limits.source_file, (kConfigDir / "limits.toml").string());
  // seed 001 §2.5's nominal human (seed 000 gives none).
  EXPECT_DOUBLE_EQ(p.subject.mass_kg, 78.0);
  EXPECT_DOUBLE_EQ(p.subject.height_m, 1.78);
  // Seed 000's 100 N thorax test pulse (§II.E) is then inside its 5-15 % BW range (§II.G).
  EXPECT_GT(100.0 / p.subject.weight_n(), 0.05);
  EXPECT_LT(100.0 / p.subject.weight_n(), 0.15);
  ASSERT_TRUE(p.provenance.has_value());
  const auto& entries = p.provenance->entries;
  EXPECT_TRUE(std::any_of(entries.begin(), entries.end(),
                          [](const auto& e) { return e.first == "reconstruction"; }));
}

TEST(Seed000Profile, HasTableIsSixteenChannels) {
  // Table I's eight groups on both sides: "an existing 16-channel implanted system" (§II.A).
  const Profile p = load_profile_by_name("seed000");
  std::set<std::string> names;
  std::set<int> channels;
  for (const Muscle& m : p.muscles) {
    names.insert(m.name);
    channels.insert(m.channel);
  }
  std::set<std::string> expected;
  for (const char* side : {"r_", "l_"}) {
    for (const char* g : {"gs", "ta", "va", "am", "gx", "gm", "sm", "le"})
      expected.insert(std::string(side) + g);
  }
  EXPECT_EQ(names, expected);
  ASSERT_EQ(channels.size(), 16u);
  EXPECT_EQ(*channels.begin(), 1);
  EXPECT_EQ(*channels.rbegin(), 16);
}

TEST(Seed000Profile, BaselineIsTheMaximalConstantExcitation) {
  // §II.F: "all muscles fully excited (excitation = 1.0) except the ankle plantarflexors, which
  // were adjusted to 0.262"; nothing is modulated by the CoP controller.
  const Profile p = load_profile_by_name("seed000");
  for (const Muscle& m : p.muscles) {
    EXPECT_EQ(m.function, MuscleFunction::postural) << m.name;
    EXPECT_DOUBLE_EQ(m.strength_scale, 1.0) << m.name;  // Table I's SCI moments
    EXPECT_EQ(m.saturation_us, m.p_max_us) << m.name;   // no PW above saturation
    const double e = excitation(m, m.p_norm_us);
    if (m.name.substr(2) == "gs") {
      EXPECT_NEAR(e, 0.262, 0.005) << m.name;
    } else {
      EXPECT_EQ(m.p_norm_us, m.p_max_us) << m.name;
      EXPECT_DOUBLE_EQ(e, 1.0) << m.name;
    }
    EXPECT_FALSE(m.lean_p_norm_us.has_value()) << m.name;
  }
  ASSERT_EQ(p.postures.size(), 1u);  // one setpoint posture (§II)
  EXPECT_EQ(p.postures[0].name, "erect");
}

TEST(Seed000Profile, GroupsOfSeveralMusclesUseANerveCuff) {
  // Table I drives soleus + gastrocnemius and the three vasti each from one channel; the
  // simulated subject gives gs its whole 55 N m only on a nerve cuff (sim/muscle_table.cpp).
  const Profile p = load_profile_by_name("seed000");
  for (const Muscle& m : p.muscles) {
    const std::string g = m.name.substr(2);
    const bool cuff = g == "gs" || g == "va";
    EXPECT_EQ(m.electrode, cuff ? Electrode::nerve_cuff : Electrode::intramuscular) << m.name;
  }
}

TEST(Seed000Profile, ErectTargetIsTheCentreOfTheBaseOfSupport) {
  // §II: the setpoint is "located above the center of the BOS".
  const Profile p = load_profile_by_name("seed000");
  double lo = 1e9, hi = -1e9, ylo = 1e9, yhi = -1e9;
  for (const Vec2& v : p.base_of_support_mm) {
    lo = std::min(lo, v.x);
    hi = std::max(hi, v.x);
    ylo = std::min(ylo, v.y);
    yhi = std::max(yhi, v.y);
  }
  const Posture& erect = p.postures[p.erect_index()];
  EXPECT_DOUBLE_EQ(erect.target_x_mm, (lo + hi) / 2.0);
  EXPECT_DOUBLE_EQ(erect.target_y_mm, (ylo + yhi) / 2.0);
}

TEST(Seed000Profile, ArmsAreSeed000sUpperExtremityPid) {
  // §II.E's 100 ms delay; §III.C's "327N/m, 37N/m-sec, and 719N-sec/m".
  const Profile p = load_profile_by_name("seed000");
  EXPECT_DOUBLE_EQ(p.upper_extremity.delay_s, 0.1);
  EXPECT_DOUBLE_EQ(p.upper_extremity.kp_n_per_m, 327.0);
  EXPECT_DOUBLE_EQ(p.upper_extremity.ki_n_per_m_s, 37.0);
  // kd stays at the default 100 N s/m (sim/upper_extremity.hpp: 719 rings through the delay).
  EXPECT_DOUBLE_EQ(p.upper_extremity.kd_n_s_per_m, UpperExtremityModel{}.kd_n_s_per_m);
  // No CoP controller in seed 000: zero gains, and the required pulls at its smallest 5 % BW.
  EXPECT_EQ(
      p.gains_ap.kp + p.gains_ap.kd + p.gains_ap.ki + p.gains_ml.kp + p.gains_ml.kd + p.gains_ml.ki,
      0.0);
  EXPECT_DOUBLE_EQ(p.pulls.fo_pct_bw, 5.0);
  EXPECT_DOUBLE_EQ(p.pulls.le_pct_bw, 5.0);
}

}  // namespace
}  // namespace stance::config
