// The site limits file, a profile's [limits] (narrow only), where limits and profiles are
// found, and the small Profile helpers.
#include <gtest/gtest.h>

#include <cstdlib>

#include "tests/config/config_fixture.hpp"

namespace stance::config::testing {
namespace {

TEST(SiteLimitsFile, UnknownMissingAndWrongKeys) {
  auto text = replaced(kTestLimits, "pulse_frequency_hz = 20.0\n", "pulse_frequency = 20.0\n");
  text = replaced(text, "[electrode.surface]\namplitude_max_ma = 100.0\ncharge_max_uc = 25.0\n", "");
  text = replaced(text, "slew_limit_us_per_s = 5000.0", "slew_limit_us_per_s = \"fast\"");
  text = replaced(text, "amplitude_max_ma = 2.0", "amplitude_max_ma = 2.0\ncharge_max_nc = 500");
  text += "[electrode.percutaneous]\namplitude_max_ma = 20.0\ncharge_max_uc = 5.0\n";
  const auto problems = problems_loading_limits(text);
  EXPECT_TRUE(HasProblem(problems, "pulse_frequency", "20", "unknown key"));
  EXPECT_TRUE(HasProblem(problems, "pulse_frequency_hz", "(missing)", "required"));
  EXPECT_TRUE(HasProblem(problems, "electrode.surface", "(missing)", "required"));
  EXPECT_TRUE(HasProblem(problems, "slew_limit_us_per_s", "\"fast\"", "must be a number"));
  EXPECT_TRUE(HasProblem(problems, "electrode.nerve_cuff.charge_max_nc", "500", "unknown key"));
  EXPECT_TRUE(HasProblem(problems, "electrode.percutaneous", "(table)", "unknown key"));
}

TEST(SiteLimitsFile, NonPositiveNanAndImplausibleValues) {
  auto text = replaced(kTestLimits, "hardware_pw_max_us = 250", "hardware_pw_max_us = 0");
  text = replaced(text, "standing_time_limit_s = 1800.0", "standing_time_limit_s = nan");
  text = replaced(text, "amplitude_max_ma = 100.0", "amplitude_max_ma = 100000.0");  // uA, not mA
  text = replaced(text, "charge_max_uc = 0.5", "charge_max_uc = -0.5");
  const auto problems = problems_loading_limits(text);
  EXPECT_TRUE(HasProblem(problems, "hardware_pw_max_us", "0", "> 0 and <= 1000 us"));
  EXPECT_TRUE(HasProblem(problems, "standing_time_limit_s", "nan", "finite"));
  EXPECT_TRUE(HasProblem(problems, "electrode.surface.amplitude_max_ma", "100000", "<= 200 mA"));
  EXPECT_TRUE(HasProblem(problems, "electrode.nerve_cuff.charge_max_uc", "-0.5", "> 0"));
  EXPECT_EQ(problems.size(), 4u);
}

TEST(SiteLimitsFile, HardwareMaxIsWholeMicroseconds) {
  const auto problems = problems_loading_limits(replaced(kTestLimits, "hardware_pw_max_us = 250", "hardware_pw_max_us = 250.5"));
  EXPECT_TRUE(HasProblem(problems, "hardware_pw_max_us", "250.5", "must be an integer"));
}

TEST(ProfileLimits, NarrowingApplies) {
  TempConfig dir;
  const SiteLimits site = load_limits(dir.write("limits.toml", kTestLimits));
  const std::string text = kValidProfile +
                           "[limits]\nslew_limit_us_per_s = 1000.0\nstanding_time_limit_s = 900\n"
                           "[limits.electrode.nerve_cuff]\ncharge_max_uc = 0.2\n";
  const Profile p = load_profile(dir.write("subjects/T1.toml", text), site);
  EXPECT_DOUBLE_EQ(p.limits.slew_limit_us_per_s, 1000.0);
  EXPECT_DOUBLE_EQ(p.limits.standing_time_limit_s, 900.0);
  EXPECT_DOUBLE_EQ(p.limits.of(Electrode::nerve_cuff).charge_max_uc, 0.2);
  // Everything not named keeps the site value.
  EXPECT_EQ(p.limits.hardware_pw_max_us, 250);
  EXPECT_DOUBLE_EQ(p.limits.of(Electrode::nerve_cuff).amplitude_max_ma, 2.0);
  EXPECT_DOUBLE_EQ(p.limits.of(Electrode::surface).amplitude_max_ma, 100.0);
  EXPECT_EQ(p.limits.source_file, site.source_file);
}

TEST(ProfileLimits, NarrowedLimitIsTheOneMusclesAreCheckedAgainst) {
  // l_gx's p_max 250 is fine for the site (250) but not for a profile that narrows to 200.
  const auto problems = problems_loading(kValidProfile + "[limits]\nhardware_pw_max_us = 200\n");
  EXPECT_TRUE(HasProblem(problems, "muscle[l_gx].p_max_us", "250", "hardware maximum pulse width 200 us"));
}

TEST(ProfileLimits, WideningFails) {
  const auto problems = problems_loading(
      kValidProfile + "[limits]\nhardware_pw_max_us = 300\n[limits.electrode.nerve_cuff]\namplitude_max_ma = 12.5\n");
  EXPECT_TRUE(HasProblem(problems, "limits.hardware_pw_max_us", "300", "wider than the site limit 250"));
  EXPECT_TRUE(HasProblem(problems, "limits.electrode.nerve_cuff.amplitude_max_ma", "12.5",
                         "wider than the site limit 2 mA"));
  // The widened amplitude was not applied: Table 2's 12.5 mA would still be rejected.
}

TEST(ProfileLimits, UnknownKeyInLimits) {
  const auto problems = problems_loading(kValidProfile + "[limits]\nmax_pw = 200\n");
  EXPECT_TRUE(HasProblem(problems, "limits.max_pw", "200", "unknown key"));
}

TEST(LimitsLookup, ExplicitPathWins) {
  EXPECT_EQ(resolve_limits_path("/somewhere/subjects/S1.toml", "/site/limits.toml"),
            fs::path("/site/limits.toml"));
}

TEST(LimitsLookup, BesideTheSubjectsDirectoryTheProfileLivesIn) {
  TempConfig dir;
  const fs::path profile = dir.write("subjects/T1.toml", kValidProfile);
  // No limits.toml there yet: the default config directory's.
  EXPECT_EQ(resolve_limits_path(profile), default_config_dir() / "limits.toml");
  const fs::path limits = dir.write("limits.toml", kTestLimits);
  EXPECT_EQ(resolve_limits_path(profile), limits);
  // A profile that does not live in a subjects/ directory uses the default one.
  const fs::path loose = dir.write("elsewhere/T1.toml", kValidProfile);
  EXPECT_EQ(resolve_limits_path(loose), default_config_dir() / "limits.toml");
}

TEST(LimitsLookup, LoadByPathPicksUpTheLocalLimits) {
  TempConfig dir;
  dir.write("limits.toml", replaced(kTestLimits, "slew_limit_us_per_s = 5000.0", "slew_limit_us_per_s = 4321.0"));
  const fs::path profile = dir.write("subjects/T1.toml", kValidProfile);
  const Profile p = load_profile_by_name(profile.string());
  EXPECT_DOUBLE_EQ(p.limits.slew_limit_us_per_s, 4321.0);
  EXPECT_EQ(p.limits.source_file, (dir.root() / "limits.toml").string());
  // --limits FILE overrides the local one.
  const fs::path other = dir.write("site/limits.toml", kTestLimits);
  EXPECT_DOUBLE_EQ(load_profile_by_name(profile.string(), other).limits.slew_limit_us_per_s, 5000.0);
}

TEST(ProfileLookup, ByNameInTheDefaultConfigDirectory) {
  EXPECT_EQ(resolve_profile_path("S1"), default_config_dir() / "subjects" / "S1.toml");
  EXPECT_EQ(default_config_dir(), fs::path(STANCE_SOURCE_DIR) / "config");
}

TEST(ProfileLookup, AnExistingFileIsUsedAsIs) {
  TempConfig dir;
  const fs::path profile = dir.write("T9.toml", kValidProfile);
  EXPECT_EQ(resolve_profile_path(profile.string()), profile);
}

TEST(ProfileLookup, UnknownNameListsTheAvailableProfiles) {
  try {
    resolve_profile_path("S7");
    FAIL() << "resolved a profile that does not exist";
  } catch (const ConfigError& e) {
    EXPECT_TRUE(HasProblem(e.problems(), "profile", "\"S7\"", "no profile of that name"));
    EXPECT_TRUE(HasProblem(e.problems(), "profile", "\"S7\"", ": S1, S2"));
  }
  try {
    resolve_profile_path("nowhere/S1.toml");
    FAIL() << "resolved a path that does not exist";
  } catch (const ConfigError& e) {
    EXPECT_TRUE(HasProblem(e.problems(), "profile", "\"nowhere/S1.toml\"", "no such profile file"));
  }
}

TEST(ProfileLookup, EnvironmentVariableMovesTheConfigDirectory) {
  TempConfig dir;
  dir.write("limits.toml", replaced(kTestLimits, "standing_time_limit_s = 1800.0", "standing_time_limit_s = 600.0"));
  dir.write("subjects/T1.toml", kValidProfile);
  dir.write("model_bounds.toml", shipped_model_bounds());
  const ScopedConfigDir env(dir.root());
  EXPECT_EQ(default_config_dir(), dir.root());
  const Profile p = load_profile_by_name("T1");
  EXPECT_EQ(p.subject.name, "T1");
  EXPECT_DOUBLE_EQ(p.limits.standing_time_limit_s, 600.0);
  EXPECT_THROW(resolve_profile_path("S1"), ConfigError);  // not in this config directory
}

TEST(ProfileDefaults, OptionalKeysTakeDocumentedDefaults) {
  TempConfig dir;
  const SiteLimits site = load_limits(dir.write("limits.toml", kTestLimits));
  const Profile p = load_profile(dir.write("subjects/T1.toml", kValidProfile), site);
  EXPECT_DOUBLE_EQ(p.control.sit_to_stand_s, 3.0);
  EXPECT_DOUBLE_EQ(p.control.stand_to_sit_s, 3.0);
  EXPECT_DOUBLE_EQ(p.control.posture_change_s, 2.0);
  EXPECT_EQ(p.control.cop_filter, CopFilter::none);
  EXPECT_DOUBLE_EQ(p.plates.left_center_m.y, 0.11);
  EXPECT_DOUBLE_EQ(p.plates.right_center_m.y, -0.11);
  const Muscle* gs = p.find_muscle("r_gs");
  EXPECT_EQ(gs->threshold_us, 20);   // intramuscular default
  EXPECT_EQ(gs->saturation_us, 200);
  EXPECT_EQ(p.find_muscle("l_am")->threshold_us, 10);  // nerve cuff default
  EXPECT_FALSE(p.find_muscle("l_gx")->plane.has_value());
  EXPECT_FALSE(p.subject.age_years.has_value());
}

TEST(ProfileDefaults, ForcePlatesAreConvertedToMetres) {
  TempConfig dir;
  const SiteLimits site = load_limits(dir.write("limits.toml", kTestLimits));
  const Profile p = load_profile(
      dir.write("subjects/T1.toml", kValidProfile + "[force_plates]\nleft_center_mm = [15, 120]\nright_center_mm = [-5, -100]\n"),
      site);
  EXPECT_DOUBLE_EQ(p.plates.left_center_m.x, 0.015);
  EXPECT_DOUBLE_EQ(p.plates.left_center_m.y, 0.12);
  EXPECT_DOUBLE_EQ(p.plates.right_center_m.x, -0.005);
  EXPECT_DOUBLE_EQ(p.plates.right_center_m.y, -0.1);
}

TEST(ProfileHelpers, FindErectAndWeight) {
  Profile p;
  p.subject.mass_kg = 68.6;
  EXPECT_NEAR(p.subject.weight_n(), 673.0, 0.1);
  EXPECT_THROW(p.erect_index(), std::logic_error);
  p.postures = {{"forward", 60, 0, 10}, {"erect", 20, 0, 10}};
  EXPECT_EQ(p.erect_index(), 1u);
  EXPECT_EQ(p.find_posture("forward")->target_x_mm, 60.0);
  EXPECT_EQ(p.find_posture("sideways"), nullptr);
  EXPECT_TRUE(p.find_posture("forward")->leaning());
  EXPECT_FALSE(p.find_posture("erect")->leaning());
  EXPECT_EQ(p.find_muscle("r_gs"), nullptr);
}

TEST(ProfileHelpers, ShannonLimit) {
  // log10(D) + log10(Q) <= 1.85 with D = Q / area.
  EXPECT_TRUE(within_shannon_limit(0.72, 10.0));   // 0.857 - 0.143 = 0.71
  EXPECT_FALSE(within_shannon_limit(5.0, 10.0));   // 1.699 + 0.699 = 2.40
  // Boundary: Q^2 / A = 10^1.85 -> Q = sqrt(70.79 * 0.1 cm^2) = 2.6607 uC on 10 mm^2.
  EXPECT_TRUE(within_shannon_limit(2.660, 10.0));
  EXPECT_FALSE(within_shannon_limit(2.662, 10.0));
  EXPECT_TRUE(within_shannon_limit(25.0, 2500.0));  // a 5 x 5 cm surface electrode at 100 mA x 250 us
  EXPECT_TRUE(within_shannon_limit(0.0, 10.0));
  EXPECT_FALSE(within_shannon_limit(1.0, 0.0));
  EXPECT_TRUE(within_shannon_limit(5.0, 10.0, 2.5));  // k is a parameter
}

TEST(ProfileHelpers, ToStringSpellsTheProfileKeywords) {
  EXPECT_EQ(to_string(MuscleFunction::controlled), "controlled");
  EXPECT_EQ(to_string(MuscleFunction::postural), "postural");
  EXPECT_EQ(to_string(Plane::ap), "ap");
  EXPECT_EQ(to_string(Plane::ml), "ml");
  EXPECT_EQ(to_string(Electrode::nerve_cuff), "nerve_cuff");
  EXPECT_EQ(to_string(Electrode::intramuscular), "intramuscular");
  EXPECT_EQ(to_string(Electrode::epimysial), "epimysial");
  EXPECT_EQ(to_string(Electrode::surface), "surface");
  EXPECT_EQ(to_string(CopFilter::butterworth3_10hz), "butterworth3_10hz");
  EXPECT_EQ(to_string(CopFilter::none), "none");
}

}  // namespace
}  // namespace stance::config::testing
