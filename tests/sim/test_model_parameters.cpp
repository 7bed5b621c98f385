// The model's free parameters are profile data (issue 12 §1): a profile that spells out the
// defaults simulates bit for bit like one that leaves them out, and values away from the
// defaults reach the simulated subject.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "config/load.hpp"
#include "config/model_bounds.hpp"
#include "sim/world.hpp"
#include "tests/sim/sim_test_support.hpp"

namespace stance::sim {
namespace {

namespace fs = std::filesystem;

const fs::path kConfig = fs::path(STANCE_SOURCE_DIR) / "config";

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string exact(double v) {
  std::ostringstream os;
  os << std::setprecision(std::numeric_limits<double>::max_digits10) << v;
  return os.str();
}

// S1.toml with `edit` applied, loaded from a throw-away subjects/ directory against the
// shipped limits and model bounds.
class EditedS1 {
 public:
  explicit EditedS1(const std::string& tag) {
    std::string name = "stance_sim_model_";
    name.append(tag).append("_").append(std::to_string(::getpid()));
    dir_ = fs::temp_directory_path() / name;
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "subjects");
    text_ = read_text(kConfig / "subjects" / "S1.toml");
  }
  ~EditedS1() {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  EditedS1(const EditedS1&) = delete;
  EditedS1& operator=(const EditedS1&) = delete;

  void append(const std::string& toml) { text_.append("\n").append(toml).append("\n"); }
  // Adds `line` to the [[muscle]] table named `muscle` (after its name line).
  void add_to_muscle(const std::string& muscle, const std::string& line) {
    // Built by append: GCC 12's -Wrestrict misfires on `"literal" + std::string` at -O3.
    std::string name_line = "name = \"";
    name_line.append(muscle).append("\"");
    const auto at = text_.find(name_line);
    ASSERT_NE(at, std::string::npos) << muscle;
    std::string inserted = "\n";
    inserted.append(line);
    text_.insert(text_.find('\n', at), inserted);
  }
  config::Profile load() const {
    const fs::path file = dir_ / "subjects" / "S1.toml";
    std::ofstream(file) << text_;
    return config::load_profile(file, config::load_limits(kConfig / "limits.toml"));
  }

 private:
  fs::path dir_;
  std::string text_;
};

struct Trace {
  std::vector<Truth> truth;
  std::vector<ForcePlateSample> plates;
  std::vector<WalkerSample> walker;
};

// Standing with `stim` (rise over 3 s), a 3 % BW rightward pull at 8 s, to 12 s; noise on.
Trace run(const config::Profile& p, const std::vector<safety::ChannelCommand>& stim) {
  SimOptions o;
  o.seed = 7;
  World w(p, o);
  w.apply_stimulation(stim);
  w.begin_rise(0, from_seconds(3.0));
  Trace t;
  while (w.now() < from_seconds(12.0)) {
    w.advance_to(w.now() + from_ms(10));
    w.apply_stimulation(stim);
    if (w.now() == from_seconds(8.0)) w.start_pull(test::pull(PullDirection::ri, 3.0, p));
    t.truth.push_back(w.truth());
    t.plates.push_back(w.plates());
    t.walker.push_back(w.walker());
  }
  return t;
}

bool same_bits(const void* a, const void* b, std::size_t n) { return std::memcmp(a, b, n) == 0; }

TEST(ModelParameters, ExplicitDefaultsSimulateBitForBitLikeNoTable) {
  const config::Profile plain = test::subject("S1");
  EditedS1 edited("defaults");
  const config::UpperExtremityModel d;
  std::string table = "[upper_extremity]";
  for (const config::UpperExtremityKey& k : config::upper_extremity_keys()) {
    table.append("\n").append(k.name).append(" = ").append(exact(d.*k.value));
  }
  edited.append(table);
  edited.add_to_muscle("r_gs", "strength_scale = 1.0");
  edited.add_to_muscle("l_gm", "strength_scale = 1");
  const config::Profile spelled = edited.load();
  ASSERT_EQ(spelled.upper_extremity, plain.upper_extremity);

  const Trace a = run(plain, test::baseline(plain));
  const Trace b = run(spelled, test::baseline(spelled));
  ASSERT_EQ(a.truth.size(), b.truth.size());
  ASSERT_FALSE(a.truth.back().fallen) << a.truth.back().fall_reason;
  for (std::size_t i = 0; i < a.truth.size(); ++i) {
    const Truth& x = a.truth[i];
    const Truth& y = b.truth[i];
    ASSERT_TRUE(same_bits(&x.com_m, &y.com_m, sizeof(Vec3))) << "sample " << i;
    ASSERT_TRUE(same_bits(&x.cop_m, &y.cop_m, sizeof(Vec2))) << "sample " << i;
    ASSERT_TRUE(same_bits(&x.walker_force_n, &y.walker_force_n, sizeof(Vec3))) << "sample " << i;
    ASSERT_TRUE(same_bits(&x.shoulder_m, &y.shoulder_m, sizeof(Vec3))) << "sample " << i;
    ASSERT_TRUE(same_bits(&x.ankle_pitch_rad, &y.ankle_pitch_rad, sizeof(double))) << "sample " << i;
    ASSERT_TRUE(same_bits(&x.coronal_rad, &y.coronal_rad, sizeof(double))) << "sample " << i;
    ASSERT_TRUE(same_bits(&a.plates[i].left.wrench, &b.plates[i].left.wrench, sizeof(Wrench)));
    ASSERT_TRUE(same_bits(&a.plates[i].right.wrench, &b.plates[i].right.wrench, sizeof(Wrench)));
    ASSERT_TRUE(same_bits(&a.walker[i].left, &b.walker[i].left, sizeof(Vec3)));
    ASSERT_TRUE(same_bits(&a.walker[i].right, &b.walker[i].right, sizeof(Vec3)));
  }
}

TEST(ModelParameters, UpperExtremityKeysReachTheWorld) {
  EditedS1 edited("ue");
  edited.append(
      "[upper_extremity]\ndelay_s = 0.15\nkp_n_per_m = 250.0\nki_n_per_m_s = 20.0\n"
      "kd_n_s_per_m = 80.0\nintrinsic_stiffness_n_per_m = 150.0\n"
      "intrinsic_damping_n_s_per_m = 30.0\nforce_cap_bw = 0.2");
  const config::Profile p = edited.load();
  const config::Profile plain = test::subject("S1");
  World w(p, test::quiet_options());
  World w0(plain, test::quiet_options());
  const double weight = p.subject.weight_n();
  EXPECT_DOUBLE_EQ(w.upper_extremity().max_force_n(), 0.2 * weight);
  EXPECT_DOUBLE_EQ(w0.upper_extremity().max_force_n(), 0.3 * weight);
  const UpperExtremityParams& u = w.upper_extremity().params();
  EXPECT_EQ(u.delay_s, 0.15);
  EXPECT_EQ(u.kp, 250.0);
  EXPECT_EQ(u.ki, 20.0);
  EXPECT_EQ(u.kd, 80.0);
  EXPECT_EQ(u.intrinsic_k, 150.0);
  EXPECT_EQ(u.intrinsic_b, 30.0);
  EXPECT_EQ(u.max_force_fraction_bw, 0.2);
}

// What a step of right-GS stimulation does to the CoP, before the arms (whose integral pulls
// the CoP back to the display's target, sim/upper_extremity.hpp) take it over.
struct StepResponse {
  double peak_forward_m = 0.0;  // largest CoP x above its value at the step
  double walker_x_change_n = 0.0;  // walker force x, 3 s after the step minus before it
};

StepResponse gs_step(const config::Profile& p) {
  World w(p, test::quiet_options());
  const auto baseline = test::baseline(p);
  test::stand(w, baseline, from_seconds(8.0));
  EXPECT_FALSE(w.truth().fallen) << w.truth().fall_reason;
  const double cop0 = w.truth().cop_m.x;
  const double walker0 = w.truth().walker_force_n.x;
  const auto stepped = test::commands(p, [](const config::Muscle& m) {
    return m.name == "r_gs" ? m.p_max_us : m.p_norm_us;  // 0 at S1's erect baseline
  });
  StepResponse r;
  while (w.now() < from_seconds(11.0)) {
    w.advance_to(w.now() + from_ms(10));
    w.apply_stimulation(stepped);
    r.peak_forward_m = std::max(r.peak_forward_m, w.truth().cop_m.x - cop0);
  }
  EXPECT_FALSE(w.truth().fallen) << w.truth().fall_reason;
  r.walker_x_change_n = w.truth().walker_force_n.x - walker0;
  return r;
}

TEST(ModelParameters, HalfStrengthRightGastrocnemiusHalvesItsEffect) {
  const config::Profile plain = test::subject("S1");
  EditedS1 edited("gs");
  edited.add_to_muscle("r_gs", "strength_scale = 0.5");
  const config::Profile weak = edited.load();
  const int channel = plain.find_muscle("r_gs")->channel;
  {
    World a(plain, test::quiet_options());
    World b(weak, test::quiet_options());
    EXPECT_EQ(b.muscles()[b.muscles().index_of_channel(channel)].share,
              0.5 * a.muscles()[a.muscles().index_of_channel(channel)].share);
  }
  const StepResponse full = gs_step(plain);
  const StepResponse half = gs_step(weak);
  std::printf("r_gs 0 -> p_max step: CoP peak forward %.2f mm (scale 1) vs %.2f mm (0.5); "
              "walker x change %.2f N vs %.2f N\n",
              full.peak_forward_m * 1e3, half.peak_forward_m * 1e3, full.walker_x_change_n,
              half.walker_x_change_n);
  ASSERT_GT(full.peak_forward_m, 0.002) << "the step must move the CoP forward at all";
  // About half the plantarflexion moment, about half the CoP excursion (the arms' reaction
  // through the delay makes it not exactly half).
  // The simulated subject is linear enough here that half the moment gives half of both (8.93
  // vs 4.48 mm, 10.25 vs 5.12 N when written).
  EXPECT_NEAR(half.peak_forward_m / full.peak_forward_m, 0.5, 0.05);
  ASSERT_GT(full.walker_x_change_n, 2.0) << "the arms must take up the GS moment";
  EXPECT_NEAR(half.walker_x_change_n / full.walker_x_change_n, 0.5, 0.05);
}

TEST(ModelParameters, StiffestArmsTheBoundsAllowStandThroughAPull) {
  // The stiffest arm model config/model_bounds.toml allows (one of issue 12 §3's tune cases).
  // Its opposite corner, most_compliant_upper_extremity(), is not asserted: with kp = ki = kd
  // = 0 this model's arms carry no steady load (the integral carries it) and S1 falls at
  // baseline, which the tune has to report, not hide.
  const config::ModelBounds bounds = config::load_model_bounds(kConfig / "model_bounds.toml");
  config::Profile p = test::subject("S1");
  p.upper_extremity = bounds.stiffest_upper_extremity();
  const Trace t = run(p, test::baseline(p));
  ASSERT_FALSE(t.truth.back().fallen) << t.truth.back().fall_reason;
  double peak_walker = 0.0;
  for (const Truth& x : t.truth) peak_walker = std::max(peak_walker, test::horizontal(x.walker_force_n));
  // Bounded by the cap (the model's own limit), so the arms did not run away.
  EXPECT_LE(peak_walker, p.upper_extremity.force_cap_bw * p.subject.weight_n() * (1.0 + 1e-9));
  EXPECT_EQ(t.truth.back().phase, SubjectPhase::standing);
}

}  // namespace
}  // namespace stance::sim
