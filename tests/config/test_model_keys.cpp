// The simulated subject's model keys ([upper_extremity], strength_scale, [provenance]) and
// config/model_bounds.toml: each key parses, an out-of-bounds or unknown one is refused naming
// the file, key, value and rule with the bound's source, and check-config prints them.
#include <gtest/gtest.h>

#include <charconv>

#include "config/model_bounds.hpp"
#include "config_fixture.hpp"

namespace stance::config::testing {
namespace {

// As the loader quotes numbers: shortest round-trip digits, fixed notation.
std::string shortest(double v) {
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed);
  return std::string(buf, res.ptr);
}

const fs::path kShippedBounds = fs::path(STANCE_SOURCE_DIR) / "config" / "model_bounds.toml";

Profile load_text(const std::string& profile_text) {
  TempConfig dir("_ok");
  const SiteLimits limits = load_limits(dir.write("limits.toml", kTestLimits));
  return load_profile(dir.write("subjects/T1.toml", profile_text), limits);
}

std::string with_r_gs(const std::string& line) {
  return replaced(kValidProfile, "name = \"r_gs\"\n", "name = \"r_gs\"\n" + line + "\n");
}

TEST(ModelKeys, EveryUpperExtremityKeyParses) {
  const ModelBounds bounds = load_model_bounds(kShippedBounds);
  const UpperExtremityModel defaults;
  for (const UpperExtremityKey& k : upper_extremity_keys()) {
    // A value inside the bounds that differs from the default.
    const ModelBound& b = bounds.*k.bound;
    const double v = (b.min + defaults.*k.value) / 2.0;
    ASSERT_NE(v, defaults.*k.value) << k.name;
    const Profile p = load_text(kValidProfile + "[upper_extremity]\n" + std::string(k.name) + " = " +
                                shortest(v) + "\n");
    EXPECT_EQ(p.upper_extremity.*k.value, v) << k.name;
    UpperExtremityModel others = p.upper_extremity;
    others.*k.value = defaults.*k.value;
    EXPECT_EQ(others, defaults) << k.name << " changed another key";
  }
}

TEST(ModelKeys, AbsentKeysKeepTheDefaults) {
  const Profile p = load_text(kValidProfile);
  EXPECT_EQ(p.upper_extremity, UpperExtremityModel{});
  for (const Muscle& m : p.muscles) EXPECT_EQ(m.strength_scale, 1.0) << m.name;
  EXPECT_FALSE(p.provenance.has_value());
}

TEST(ModelKeys, OutOfBoundsUpperExtremityNamesFileKeyValueRuleAndSource) {
  const ModelBounds bounds = load_model_bounds(kShippedBounds);
  for (const UpperExtremityKey& k : upper_extremity_keys()) {
    const ModelBound& b = bounds.*k.bound;
    const double v = b.max * 1.5 + 1.0;
    const auto problems = problems_loading(kValidProfile + "[upper_extremity]\n" + std::string(k.name) +
                                           " = " + shortest(v) + "\n");
    ASSERT_EQ(problems.size(), 1u) << k.name;
    const ConfigProblem& p = problems[0];
    EXPECT_NE(p.file.find("subjects/T1.toml"), std::string::npos) << p.message();
    EXPECT_EQ(p.key, "upper_extremity." + std::string(k.name));
    EXPECT_EQ(p.value, shortest(v));
    const std::string rule = "must be in [" + shortest(b.min) + ", " + shortest(b.max) + "]";
    EXPECT_EQ(p.rule.rfind(rule, 0), 0u) << p.rule;
    EXPECT_NE(p.rule.find(kShippedBounds.string() + ": " + b.source), std::string::npos) << p.rule;
  }
  // Below the floor too.
  EXPECT_TRUE(HasProblem(problems_loading(kValidProfile + "[upper_extremity]\ndelay_s = 0.01\n"),
                         "upper_extremity.delay_s", "0.01", "must be in [0.05, 0.25] s"));
}

TEST(ModelKeys, UnknownOrMistypedUpperExtremityKeysAreRefused) {
  EXPECT_TRUE(HasProblem(problems_loading(kValidProfile + "[upper_extremity]\ndelay_ms = 100\n"),
                         "upper_extremity.delay_ms", "100", "unknown key (allowed here: delay_s,"));
  EXPECT_TRUE(HasProblem(problems_loading(kValidProfile + "[upper_extremity]\nkp_n_per_m = \"327\"\n"),
                         "upper_extremity.kp_n_per_m", "\"327\"", "must be a number"));
  EXPECT_TRUE(HasProblem(problems_loading("upper_extremity = 3\n" + kValidProfile), "upper_extremity",
                         "3", "must be a table"));
}

TEST(ModelKeys, StrengthScaleParsesAndIsBoundedPerMuscle) {
  EXPECT_EQ(load_text(with_r_gs("strength_scale = 0.5")).find_muscle("r_gs")->strength_scale, 0.5);
  // gs has its own ceiling (able-bodied strength, 2.7), above the global 2.
  EXPECT_EQ(load_text(with_r_gs("strength_scale = 2.5")).find_muscle("r_gs")->strength_scale, 2.5);
  const auto high = problems_loading(with_r_gs("strength_scale = 2.8"));
  EXPECT_TRUE(HasProblem(high, "muscle[r_gs].strength_scale", "2.8",
                         "must be in [0.1, 2.7] x seed 000 Table I (" + kShippedBounds.string() +
                             ": soleus/gastrocnemius"));
  // l_am: ceiling 1.69 from Table I's 0.59.
  const std::string am = replaced(kValidProfile, "name = \"l_am\"\n", "name = \"l_am\"\nstrength_scale = 1.8\n");
  EXPECT_TRUE(HasProblem(problems_loading(am), "muscle[l_am].strength_scale", "1.8", "[0.1, 1.69]"));
  EXPECT_TRUE(HasProblem(problems_loading(with_r_gs("strength_scale = 0")), "muscle[r_gs].strength_scale",
                         "0", "must be in [0.1, 2.7]"));
  EXPECT_TRUE(HasProblem(problems_loading(with_r_gs("strength_scale = \"half\"")),
                         "muscle[r_gs].strength_scale", "\"half\"", "must be a number"));
}

TEST(ModelKeys, ProvenanceIsKeptAsTomlTextAndPrinted) {
  const Profile p = load_text(kValidProfile +
                              "[provenance]\nrecording_sha256 = \"9f86d0\"\nfitted = [\"ue\", \"strength\"]\n"
                              "date = 2026-12-21\nfit_error = { walker_rms_n = 1.5 }\nnote = 'say \"hi\"'\n");
  ASSERT_TRUE(p.provenance.has_value());
  const std::vector<std::pair<std::string, std::string>> expected{
      {"date", "2026-12-21"},
      {"fit_error", "{ walker_rms_n = 1.5 }"},
      {"fitted", "[ \"ue\", \"strength\" ]"},
      {"note", "\"say \\\"hi\\\"\""},
      {"recording_sha256", "\"9f86d0\""}};
  EXPECT_EQ(p.provenance->entries, expected);
  const std::string text = describe(p);
  EXPECT_NE(text.find("Provenance (5 entries"), std::string::npos) << text;
  EXPECT_NE(text.find("  recording_sha256 = \"9f86d0\"\n"), std::string::npos) << text;
  EXPECT_NE(text.find("  fit_error = { walker_rms_n = 1.5 }\n"), std::string::npos) << text;
}

TEST(ModelKeys, DescribePrintsTheArmModelAndStrengthScales) {
  const Profile plain = load_text(kValidProfile);
  EXPECT_NE(describe(plain).find("Upper extremity model (simulated subject; defaults)"), std::string::npos);
  EXPECT_NE(describe(plain).find("Strength scales: all 1"), std::string::npos);
  const Profile p = load_text(with_r_gs("strength_scale = 0.8") + "[upper_extremity]\nkp_n_per_m = 250\n");
  const std::string text = describe(p);
  EXPECT_NE(text.find("from [upper_extremity]"), std::string::npos) << text;
  EXPECT_NE(text.find("kp_n_per_m                        250 N/m            (default 327)"),
            std::string::npos) << text;
  EXPECT_NE(text.find("Strength scales (x seed 000 Table I, others 1): r_gs 0.8\n"), std::string::npos)
      << text;
}

TEST(ModelKeys, ShippedProfilesLoadWithTheDefaultModel) {
  for (const char* name : {"S1", "S2"}) {
    const Profile p = load_profile_by_name(name);
    EXPECT_EQ(p.upper_extremity, UpperExtremityModel{}) << name;
    for (const Muscle& m : p.muscles) EXPECT_EQ(m.strength_scale, 1.0) << name << " " << m.name;
  }
}

// --- config/model_bounds.toml itself ---------------------------------------------------------

TEST(ModelBoundsFile, ShippedFileLoadsWithDefaultsInsideAndCorners) {
  const ModelBounds b = load_model_bounds(kShippedBounds);
  EXPECT_EQ(b.source_file, kShippedBounds.string());
  const UpperExtremityModel d;
  for (const UpperExtremityKey& k : upper_extremity_keys()) {
    EXPECT_TRUE((b.*k.bound).contains(d.*k.value)) << k.name;
    EXPECT_FALSE((b.*k.bound).source.empty()) << k.name;
  }
  EXPECT_EQ(b.force_cap_bw.min, 0.03);  // seed 000 §III.C: 3-55 % BW
  EXPECT_EQ(b.force_cap_bw.max, 0.55);
  const UpperExtremityModel stiff = b.stiffest_upper_extremity();
  const UpperExtremityModel soft = b.most_compliant_upper_extremity();
  EXPECT_EQ(stiff.kp_n_per_m, b.kp_n_per_m.max);
  EXPECT_EQ(stiff.intrinsic_stiffness_n_per_m, b.intrinsic_stiffness_n_per_m.max);
  EXPECT_EQ(stiff.delay_s, b.delay_s.min);
  EXPECT_EQ(soft.kd_n_s_per_m, b.kd_n_s_per_m.min);
  EXPECT_EQ(soft.delay_s, b.delay_s.max);
  EXPECT_EQ(stiff.force_cap_bw, d.force_cap_bw);
  EXPECT_EQ(soft.force_cap_bw, d.force_cap_bw);
  EXPECT_EQ(&b.strength_bound("r_gm_2"), &b.strength_scale_by_muscle.at("gm"));
  EXPECT_EQ(&b.strength_bound("l_rf"), &b.strength_scale);  // not in seed 000 Table I
}

TEST(ModelBoundsFile, MissingFileIsAnErrorNamingIt) {
  TempConfig dir;
  const fs::path missing = dir.root() / "model_bounds.toml";
  try {
    load_model_bounds(missing);
    FAIL() << "a missing bounds file loaded";
  } catch (const ConfigError& e) {
    ASSERT_EQ(e.problems().size(), 1u);
    EXPECT_EQ(e.problems()[0].file, missing.string());
    EXPECT_NE(std::string(e.what()).find("does not exist"), std::string::npos);
  }
}

std::vector<ConfigProblem> problems_loading_bounds(const std::string& text) {
  TempConfig dir("_bounds");
  try {
    load_model_bounds(dir.write("model_bounds.toml", text));
  } catch (const ConfigError& e) {
    return e.problems();
  }
  ADD_FAILURE() << "the bounds file loaded, but it should have been rejected";
  return {};
}

TEST(ModelBoundsFile, MalformedBoundsAreRefused) {
  const std::string shipped = shipped_model_bounds();
  EXPECT_TRUE(HasProblem(problems_loading_bounds(replaced(shipped, "min = 0.05\nmax = 0.25", "min = 0.25\nmax = 0.05")),
                         "upper_extremity.delay_s.max", "0.05", "must be > min = 0.25"));
  EXPECT_TRUE(HasProblem(problems_loading_bounds(replaced(shipped, "min = 0.03\nmax = 0.55", "min = 0.4\nmax = 0.55")),
                         "upper_extremity.force_cap_bw", "[0.4, 0.55]", "must contain the default 0.3"));
  EXPECT_TRUE(HasProblem(problems_loading_bounds(replaced(shipped, "[upper_extremity.kd_n_s_per_m]\n",
                                                          "[upper_extremity.kd_n_s_per_m]\nunit = \"N s/m\"\n")),
                         "upper_extremity.kd_n_s_per_m.unit", "\"N s/m\"", "unknown key"));
  EXPECT_TRUE(HasProblem(problems_loading_bounds(replaced(shipped, "[strength_scale.by_muscle.le]",
                                                          "[strength_scale.by_muscle.xx]")),
                         "strength_scale.by_muscle.xx", "(table)", "not a muscle abbreviation"));
  EXPECT_TRUE(HasProblem(problems_loading_bounds(replaced(shipped, "min = 0.1\nmax = 2.0", "min = -0.1\nmax = 2.0")),
                         "strength_scale.min", "-0.1", "must be >= 0"));
  // A bound without its source.
  const auto at = shipped.find("source = \"3-55 %");
  std::string no_source = shipped;
  no_source.erase(at, shipped.find('\n', at) - at);
  EXPECT_TRUE(HasProblem(problems_loading_bounds(no_source), "upper_extremity.force_cap_bw.source",
                         "(missing)", "required key is missing"));
  EXPECT_TRUE(HasProblem(problems_loading_bounds("[strength_scale]\nmin = 0.1\nmax = 2\nsource = \"x\"\n"),
                         "upper_extremity", "(missing)", "required key is missing"));
}

TEST(ModelBoundsFile, ABoundsFileInTheProfilesConfigTreeIsUsed) {
  TempConfig dir;
  const SiteLimits limits = load_limits(dir.write("limits.toml", kTestLimits));
  const fs::path profile = dir.write("subjects/T1.toml", with_r_gs("strength_scale = 0.5"));
  // Without one there, the default config directory's (the shipped file) is used.
  EXPECT_EQ(resolve_model_bounds_path(profile), kShippedBounds);
  EXPECT_EQ(load_profile(profile, limits).find_muscle("r_gs")->strength_scale, 0.5);
  // This tree's own bounds put 0.5 out of range.
  const fs::path own = dir.write(
      "model_bounds.toml", replaced(shipped_model_bounds(), "[strength_scale.by_muscle.gs]\nmax = 2.7",
                                    "[strength_scale.by_muscle.gs]\nmin = 0.6\nmax = 2.7"));
  EXPECT_EQ(resolve_model_bounds_path(profile), own);
  try {
    load_profile(profile, limits);
    FAIL() << "the tree's own bounds were not used";
  } catch (const ConfigError& e) {
    EXPECT_TRUE(HasProblem(e.problems(), "muscle[r_gs].strength_scale", "0.5",
                           "must be in [0.6, 2.7] x seed 000 Table I (" + own.string()));
  }
  // A malformed bounds file beside the profile is an error naming it, not a silent fallback.
  dir.write("model_bounds.toml", "[upper_extremity\n");
  try {
    load_profile(profile, limits);
    FAIL() << "a malformed bounds file was accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.problems().at(0).file, own.string());
    EXPECT_NE(e.problems()[0].rule.find("not valid TOML"), std::string::npos);
  }
}

}  // namespace
}  // namespace stance::config::testing
