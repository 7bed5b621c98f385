// config::identity_hash: which subject and electrodes a profile describes, so that a fitted
// profile is known to match the recordings of its subject (issue 12 §1).
#include <gtest/gtest.h>

#include <utility>

#include "config/identity_hash.hpp"
#include "config/load.hpp"

namespace stance::config {
namespace {

Muscle muscle(std::string name, int channel, Electrode electrode) {
  Muscle m;
  m.name = std::move(name);
  m.channel = channel;
  m.electrode = electrode;
  return m;
}

Profile tiny_profile() {
  Profile p;
  p.subject.name = "Tiny";
  p.muscles = {muscle("r_gs", 1, Electrode::intramuscular), muscle("l_ab", 17, Electrode::surface)};
  return p;
}

// The canonical text is the format: the expected hash was computed outside stance, with
//   printf 'stance-identity 1\nsubject Tiny\nmuscle r_gs 1 intramuscular\nmuscle l_ab 17 surface\n' | sha256sum
TEST(IdentityHash, TinyProfileHasTheDocumentedTextAndItsSha256) {
  const Profile p = tiny_profile();
  EXPECT_EQ(identity_text(p),
            "stance-identity 1\n"
            "subject Tiny\n"
            "muscle r_gs 1 intramuscular\n"
            "muscle l_ab 17 surface\n");
  EXPECT_EQ(identity_hash(p), "aa4150f6fa0f9a5fb93d95b5e1c62fff0ca95a15ce971f6bcf76e4234ae19b6a");
}

TEST(IdentityHash, FittedAndTunedKeysDoNotChangeIt) {
  const Profile s1 = load_profile_by_name("S1");
  const std::string h = identity_hash(s1);
  ASSERT_EQ(h.size(), 64u);

  Profile fitted = s1;
  fitted.gains_ap.kp *= 3.0;
  fitted.gains_ml.ki = 0.0;
  fitted.gains_ml.n = 12.0;
  fitted.upper_extremity.delay_s = 0.150;
  fitted.upper_extremity.kp_n_per_m = 500.0;
  fitted.upper_extremity.intrinsic_stiffness_n_per_m = 20.0;
  for (Muscle& m : fitted.muscles) m.strength_scale = 1.25;
  fitted.muscles.front().p_norm_us += 5;
  fitted.provenance = Provenance{{{"fitted", "\"ue,strength\""}}};
  fitted.source_file = "/elsewhere/S1_fitted.toml";
  EXPECT_EQ(identity_hash(fitted), h);
}

TEST(IdentityHash, ChangesWithTheSubjectOrAnyElectrode) {
  const Profile s1 = load_profile_by_name("S1");
  const std::string h = identity_hash(s1);
  ASSERT_GE(s1.muscles.size(), 2u);

  Profile channel = s1;
  channel.muscles[3].channel = 99;
  EXPECT_NE(identity_hash(channel), h) << "channel";

  Profile electrode = s1;
  electrode.muscles[3].electrode = electrode.muscles[3].electrode == Electrode::surface
                                       ? Electrode::intramuscular
                                       : Electrode::surface;
  EXPECT_NE(identity_hash(electrode), h) << "electrode";

  Profile name = s1;
  name.muscles[3].name += "_2";
  EXPECT_NE(identity_hash(name), h) << "muscle name";

  Profile subject = s1;
  subject.subject.name = "S2";
  EXPECT_NE(identity_hash(subject), h) << "subject name";

  Profile order = s1;
  std::swap(order.muscles[0], order.muscles[1]);
  EXPECT_NE(identity_hash(order), h) << "muscle order (the CSV's pw_ columns follow it)";

  Profile fewer = s1;
  fewer.muscles.pop_back();
  EXPECT_NE(identity_hash(fewer), h) << "a muscle removed";
}

// A subject name cannot pose as a muscle line: the line break in it is escaped.
TEST(IdentityHash, ANameCannotForgeAnotherLine) {
  Profile real;
  real.subject.name = "S";
  real.muscles = {muscle("r_gs", 1, Electrode::intramuscular)};
  Profile forged;
  forged.subject.name = "S\nmuscle r_gs 1 intramuscular";
  EXPECT_NE(identity_hash(forged), identity_hash(real));
  EXPECT_EQ(identity_text(forged),
            "stance-identity 1\nsubject S\\nmuscle r_gs 1 intramuscular\n");
}

}  // namespace
}  // namespace stance::config
