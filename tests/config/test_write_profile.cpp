// config::write_profile: what stance-design identify and tune write is a profile the loader
// accepts, with the overrides in it, and a refused write leaves the target as it was.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <memory>
#include <sstream>

#include "config/write_profile.hpp"
#include "config_fixture.hpp"

namespace stance::config::testing {
namespace {

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Files in `dir` other than the ones a test wrote: a left-behind temporary shows up here.
std::vector<std::string> files_in(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

class WriteProfile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::make_unique<TempConfig>();
    dir_->write("limits.toml", kTestLimits);
    base_file_ = dir_->write("subjects/T1.toml", kValidProfile);
    base_ = load_profile_by_name(base_file_.string());
    out_ = dir_->root() / "subjects" / "T1_fitted.toml";
  }
  std::unique_ptr<TempConfig> dir_;
  fs::path base_file_, out_;
  Profile base_;
};

ProfileOverrides some_overrides() {
  ProfileOverrides o;
  o.gains_ap = PidGains{0.02, 0.0015, 0.0011, 12.0};
  o.gains_ml = PidGains{0.003, 0.0, 0.004, 5.0};
  UpperExtremityModel ue;
  ue.delay_s = 0.15;
  ue.kp_n_per_m = 250.0;
  ue.ki_n_per_m_s = 20.0;
  ue.kd_n_s_per_m = 80.0;
  ue.intrinsic_stiffness_n_per_m = 150.0;
  ue.intrinsic_damping_n_s_per_m = 30.0;
  ue.force_cap_bw = 0.25;
  o.upper_extremity = ue;
  o.strength_scales = {{"r_gs", 0.8}, {"l_am", 1.2}};
  return o;
}

Provenance some_provenance() {
  return Provenance{{{"recording_sha256", "\"ab12\""},
                     {"fitted", "[\"ue\", \"strength\"]"},
                     {"walker_rms_n", "1.25"},
                     {"date", "2026-12-21"}}};
}

TEST_F(WriteProfile, OverridesLandAndTheWrittenFileLoads) {
  const ProfileOverrides o = some_overrides();
  const Profile written = write_profile(base_, o, some_provenance(), out_);
  EXPECT_EQ(written.source_file, out_.string());
  for (const Profile& p : {written, load_profile_by_name(out_.string())}) {
    EXPECT_EQ(p.gains_ap.kp, 0.02);
    EXPECT_EQ(p.gains_ap.n, 12.0);
    EXPECT_EQ(p.gains_ml.ki, 0.004);
    EXPECT_EQ(p.upper_extremity, *o.upper_extremity);
    EXPECT_EQ(p.find_muscle("r_gs")->strength_scale, 0.8);
    EXPECT_EQ(p.find_muscle("l_am")->strength_scale, 1.2);
    EXPECT_EQ(p.find_muscle("l_gx")->strength_scale, 1.0);
    ASSERT_TRUE(p.provenance.has_value());
    const auto& e = p.provenance->entries;  // sorted by key (toml++ tables are ordered maps)
    ASSERT_EQ(e.size(), 4u);
    EXPECT_EQ(e[0], (std::pair<std::string, std::string>{"date", "2026-12-21"}));
    EXPECT_EQ(e[1], (std::pair<std::string, std::string>{"fitted", "[ \"ue\", \"strength\" ]"}));
    EXPECT_EQ(e[2], (std::pair<std::string, std::string>{"recording_sha256", "\"ab12\""}));
    EXPECT_EQ(e[3], (std::pair<std::string, std::string>{"walker_rms_n", "1.25"}));
    // What was not overridden is the base's.
    EXPECT_EQ(p.subject.name, "T1");
    EXPECT_EQ(p.postures.size(), base_.postures.size());
    EXPECT_EQ(p.muscles.size(), base_.muscles.size());
    EXPECT_EQ(p.pulls.ri_pct_bw, base_.pulls.ri_pct_bw);
  }
  const std::string text = read_text(out_);
  EXPECT_EQ(text.rfind("# Written by stance-design from " + base_file_.string(), 0), 0u) << text;
  EXPECT_EQ(files_in(out_.parent_path()), (std::vector<std::string>{"T1.toml", "T1_fitted.toml"}));
}

TEST_F(WriteProfile, ProvenanceFromALoadedProfileWritesBackUnchanged) {
  const Profile first = write_profile(base_, some_overrides(), some_provenance(), out_);
  const fs::path again = dir_->root() / "subjects" / "T1_again.toml";
  const Profile second = write_profile(first, {}, *first.provenance, again);
  EXPECT_EQ(second.provenance->entries, first.provenance->entries);
  EXPECT_EQ(second.upper_extremity, first.upper_extremity);
}

TEST_F(WriteProfile, UnknownMuscleLeavesTheTargetUntouched) {
  std::ofstream(out_) << "previous contents\n";
  ProfileOverrides o = some_overrides();
  o.strength_scales.push_back({"r_ta", 0.9});
  try {
    write_profile(base_, o, some_provenance(), out_);
    FAIL() << "an unknown muscle was accepted";
  } catch (const ConfigError& e) {
    EXPECT_TRUE(HasProblem(e.problems(), "muscle[r_ta].strength_scale", "0.9",
                           "no [[muscle]] named \"r_ta\""));
  }
  EXPECT_EQ(read_text(out_), "previous contents\n");
  EXPECT_EQ(files_in(out_.parent_path()), (std::vector<std::string>{"T1.toml", "T1_fitted.toml"}));
}

TEST_F(WriteProfile, OutOfBoundsOverrideLeavesTheTargetUntouched) {
  std::ofstream(out_) << "previous contents\n";
  ProfileOverrides o = some_overrides();
  o.upper_extremity->delay_s = 0.5;  // model_bounds.toml: [0.05, 0.25] s
  o.strength_scales = {{"r_gs", 5.0}};
  try {
    write_profile(base_, o, some_provenance(), out_);
    FAIL() << "out-of-bounds overrides were written";
  } catch (const ConfigError& e) {
    // Named as the file it would have been, not the temporary file that no longer exists.
    EXPECT_TRUE(HasProblem(e.problems(), "upper_extremity.delay_s", "0.5", "must be in [0.05, 0.25] s"));
    EXPECT_TRUE(HasProblem(e.problems(), "muscle[r_gs].strength_scale", "5", "must be in [0.1, 2.7]"));
    for (const ConfigProblem& p : e.problems()) {
      EXPECT_EQ(p.file.rfind(out_.string(), 0), 0u) << p.message();
      EXPECT_EQ(p.file.find(".tmp."), std::string::npos) << p.message();
    }
  }
  EXPECT_EQ(read_text(out_), "previous contents\n");
  EXPECT_EQ(files_in(out_.parent_path()), (std::vector<std::string>{"T1.toml", "T1_fitted.toml"}));
}

TEST_F(WriteProfile, OverwritesAPreviousResult) {
  std::ofstream(out_) << "previous contents\n";
  write_profile(base_, some_overrides(), some_provenance(), out_);
  EXPECT_EQ(load_profile_by_name(out_.string()).upper_extremity, *some_overrides().upper_extremity);
  EXPECT_EQ(files_in(out_.parent_path()), (std::vector<std::string>{"T1.toml", "T1_fitted.toml"}));
}

TEST_F(WriteProfile, ShippedS1RoundTrips) {
  // The shipped profile's comments, inline tables and [[muscle]] array survive as data.
  const fs::path s1 = dir_->write("subjects/S1.toml", read_text(fs::path(STANCE_SOURCE_DIR) / "config" /
                                                                   "subjects" / "S1.toml"));
  dir_->write("limits.toml", read_text(fs::path(STANCE_SOURCE_DIR) / "config" / "limits.toml"));
  const Profile base = load_profile_by_name(s1.string());
  ProfileOverrides o;
  o.strength_scales = {{"r_gs", 0.9}, {"l_gm", 1.1}};
  const Profile w = write_profile(base, o, some_provenance(), dir_->root() / "subjects" / "S1_fit.toml");
  ASSERT_EQ(w.muscles.size(), base.muscles.size());
  for (std::size_t i = 0; i < w.muscles.size(); ++i) {
    const Muscle& a = base.muscles[i];
    const Muscle& b = w.muscles[i];
    EXPECT_EQ(b.name, a.name);
    EXPECT_EQ(b.channel, a.channel);
    EXPECT_EQ(b.p_norm_us, a.p_norm_us);
    EXPECT_EQ(b.lean_p_norm_us, a.lean_p_norm_us);
    EXPECT_EQ(b.threshold_us, a.threshold_us);
    EXPECT_EQ(b.strength_scale, a.name == "r_gs" ? 0.9 : a.name == "l_gm" ? 1.1 : 1.0) << a.name;
  }
  EXPECT_EQ(w.gains_ap.kp, base.gains_ap.kp);
  EXPECT_EQ(w.gains_ml.ki, base.gains_ml.ki);
  EXPECT_EQ(w.upper_extremity, base.upper_extremity);
  EXPECT_EQ(w.postures.size(), base.postures.size());
  EXPECT_EQ(w.base_of_support_mm.size(), base.base_of_support_mm.size());
  EXPECT_EQ(w.subject.injury_level, base.subject.injury_level);
  // Floats as a person writes them (15.0e-3 is 0.015, not 0.014999999999999999), sections in
  // the format's order, each entry's name first.
  const std::string text = read_text(dir_->root() / "subjects" / "S1_fit.toml");
  EXPECT_NE(text.find("\n[gains.ap]\nkd = 0.0012\nki = 0.0012\nkp = 0.015\nn = 8\n"), std::string::npos) << text;
  EXPECT_LT(text.find("[subject]"), text.find("[control]"));
  EXPECT_LT(text.find("[[posture]]"), text.find("[[muscle]]"));
  EXPECT_LT(text.find("[[muscle]]"), text.find("[provenance]"));
  EXPECT_NE(text.find("[[muscle]]\nname = \"r_ta\"\n"), std::string::npos) << text;
}

TEST_F(WriteProfile, InvalidProvenanceValueIsRefused) {
  for (const char* bad : {"not quoted", "1\nextra = 2", ""}) {
    try {
      write_profile(base_, {}, Provenance{{{"note", bad}}}, out_);
      ADD_FAILURE() << "provenance value '" << bad << "' was accepted";
    } catch (const ConfigError& e) {
      ASSERT_EQ(e.problems().size(), 1u) << e.what();
      EXPECT_EQ(e.problems()[0].key, "provenance.note");
    }
    EXPECT_FALSE(fs::exists(out_));
  }
  EXPECT_EQ(files_in(out_.parent_path()), (std::vector<std::string>{"T1.toml"}));
}

}  // namespace
}  // namespace stance::config::testing
