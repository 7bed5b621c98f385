// The [joint_feedback] profile table (issue 14): absent = none; ann_pd loads eq 4's gains and
// the network file relative to the profile; pd_gravity alone; and the refusals, each naming
// the key (wrong array length, a gain outside seed 000's 0-20, an unknown law, a missing
// network file, a network the profile cannot drive).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "config/joint_network_file.hpp"
#include "config_fixture.hpp"

namespace stance::config::testing {
namespace {

JointNetwork small_network() {
  JointNetwork n;
  n.inputs = 9;
  n.hidden = 2;
  n.outputs = 2;
  n.input_lo.assign(9, -0.4);
  n.input_hi.assign(9, 0.4);
  n.output_lo = {0.0, 0.0};
  n.output_hi = {1.0, 1.0};
  for (int k = 0; k < 18; ++k) n.hidden_weights.push_back(0.1 * (k % 5) - 0.2);
  n.hidden_biases = {0.05, -0.05};
  n.output_weights = {0.5, -0.5, 0.25, 0.75};
  n.output_biases = {0.0, 0.1};
  n.channels = {{"r_gs", 13}, {"l_am", 1}};
  return n;
}

const std::string kAnnPd = R"(
[joint_feedback]
law = "ann_pd"
network = "networks/T1_net.toml"
kp = [1.0, 2.22, 2.22, 0, 0, 3.5, 3.5, 2.22, 2.22]
kd = [0.5, 1.71, 1.71, 0, 0, 0.25, 0.25, 1.71, 20]
)";

// A config tree with the network written beside the profile, in subjects/networks/.
struct Tree {
  TempConfig dir{"_jf"};
  SiteLimits limits;
  fs::path network;
  explicit Tree(const JointNetwork& net = small_network()) {
    limits = load_limits(dir.write("limits.toml", kTestLimits));
    fs::create_directories(dir.root() / "subjects" / "networks");
    network = dir.root() / "subjects" / "networks" / "T1_net.toml";
    write_joint_network(net, network);
  }
  Profile load(const std::string& text) {
    return load_profile(dir.write("subjects/T1.toml", text), limits);
  }
  std::vector<ConfigProblem> problems(const std::string& text) {
    try {
      load(text);
    } catch (const ConfigError& e) { return e.problems(); }
    ADD_FAILURE() << "the profile loaded, but it should have been refused";
    return {};
  }
};

TEST(JointFeedbackKeys, AbsentTableMeansNoJointFeedback) {
  Tree t;
  EXPECT_FALSE(t.load(kValidProfile).joint_feedback.has_value());
}

TEST(JointFeedbackKeys, AnnPdLoadsTheGainsAndTheNetworkRelativeToTheProfile) {
  Tree t;
  const Profile p = t.load(kValidProfile + kAnnPd);
  ASSERT_TRUE(p.joint_feedback.has_value());
  const JointFeedback& jf = *p.joint_feedback;
  EXPECT_EQ(jf.law, JointLaw::ann_pd);
  EXPECT_EQ(jf.kp[1], 2.22);
  EXPECT_EQ(jf.kp[3], 0.0);
  EXPECT_EQ(jf.kd[8], 20.0);
  EXPECT_EQ(jf.network, "networks/T1_net.toml");
  ASSERT_TRUE(jf.network_data.has_value());
  EXPECT_EQ(jf.network_data->source_file,
            (t.dir.root() / "subjects" / "networks" / "T1_net.toml").string());
  JointNetwork expected = small_network();
  expected.sha256 = joint_network_sha256(expected);
  expected.source_file = jf.network_data->source_file;
  EXPECT_EQ(*jf.network_data, expected);
}

TEST(JointFeedbackKeys, PdGravityNeedsNoNetworkAndRefusesAnnPdKeys) {
  Tree t;
  const Profile p = t.load(kValidProfile + "[joint_feedback]\nlaw = \"pd_gravity\"\n");
  ASSERT_TRUE(p.joint_feedback.has_value());
  EXPECT_EQ(p.joint_feedback->law, JointLaw::pd_gravity);
  EXPECT_FALSE(p.joint_feedback->network_data.has_value());
  EXPECT_TRUE(HasProblem(
      t.problems(kValidProfile +
                 "[joint_feedback]\nlaw = \"pd_gravity\"\nkp = [1, 1, 1, 1, 1, 1, 1, 1, 1]\n"),
      "joint_feedback.kp", "[1, 1", "used by law = \"ann_pd\" only"));
}

TEST(JointFeedbackKeys, RefusalsNameTheKey) {
  Tree t;
  EXPECT_TRUE(HasProblem(t.problems(kValidProfile + replaced(kAnnPd, "kp = [1.0, ", "kp = [")),
                         "joint_feedback.kp", "[2.22", "must hold 9 gains"));
  EXPECT_TRUE(HasProblem(t.problems(kValidProfile + replaced(kAnnPd, "1.71, 20]", "1.71, 20.5]")),
                         "joint_feedback.kd[8]", "20.5", "[0, 20]"));
  EXPECT_TRUE(
      HasProblem(t.problems(kValidProfile + replaced(kAnnPd, "kp = [1.0, ", "kp = [-1.0, ")),
                 "joint_feedback.kp[0]", "-1", "[0, 20]"));
  EXPECT_TRUE(HasProblem(t.problems(kValidProfile + replaced(kAnnPd, "\"ann_pd\"", "\"ann-pd\"")),
                         "joint_feedback.law", "ann-pd", "must be \"ann_pd\" or \"pd_gravity\""));
  EXPECT_TRUE(HasProblem(t.problems(kValidProfile + replaced(kAnnPd, "law = \"ann_pd\"\n", "")),
                         "joint_feedback.law", "(missing)", "required key is missing"));
  EXPECT_TRUE(HasProblem(
      t.problems(kValidProfile + replaced(kAnnPd, "T1_net.toml", "T2_net.toml")),
      "joint_feedback.network", "networks/T2_net.toml",
      "no network file at " + (t.dir.root() / "subjects" / "networks" / "T2_net.toml").string()));
  EXPECT_TRUE(HasProblem(
      t.problems(kValidProfile + replaced(kAnnPd, "network = \"networks/T1_net.toml\"\n", "")),
      "joint_feedback.network", "(missing)", "required key is missing"));
  EXPECT_TRUE(HasProblem(t.problems(kValidProfile + replaced(kAnnPd, "law = \"ann_pd\"\n",
                                                             "law = \"ann_pd\"\ngain = 1\n")),
                         "joint_feedback.gain", "1", "unknown key"));
}

TEST(JointFeedbackKeys, ANetworkThatDoesNotFitTheProfileStopsItNamingBothFiles) {
  JointNetwork net = small_network();
  net.channels[1] = {"l_ta", 4};  // not a muscle of kValidProfile
  Tree t(net);
  const auto problems = t.problems(kValidProfile + kAnnPd);
  EXPECT_TRUE(HasProblem(problems, "joint_feedback.network", "networks/T1_net.toml",
                         "network file was refused"));
  EXPECT_TRUE(HasProblem(problems, "output[1].muscle", "l_ta", "no [[muscle]] of that name"));
  for (const ConfigProblem& p : problems) {
    if (p.key == "output[1].muscle") { EXPECT_EQ(p.file, t.network.string()); }
    if (p.key == "joint_feedback.network") {
      EXPECT_EQ(p.file, (t.dir.root() / "subjects" / "T1.toml").string());
    }
  }
}

}  // namespace
}  // namespace stance::config::testing
