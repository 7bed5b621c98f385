// The simulated subject must tell a working controller from a broken one (CoP/supervisor
// issue): seed 001's protocol at the erect posture, baseline against feedback.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "app/sim_session.hpp"
#include "app/trial_runner.hpp"
#include "config/load.hpp"
#include "protocol/wilcoxon.hpp"
#include "session_helpers.hpp"

namespace stance::app {
namespace {

const config::Profile& s1() {
  static const config::Profile p = config::load_profile_by_name("S1");
  return p;
}

ProtocolResult erect_protocol(double gain_scale, std::uint64_t seed) {
  protocol::PlanOptions po;
  po.postures = {"erect"};
  const protocol::ProtocolPlan plan = protocol::make_plan(s1().pulls, seed, po);
  const SessionFactory factory = [&](protocol::Condition c, std::uint64_t trial_seed) {
    sim::SimOptions so;
    so.seed = trial_seed;
    LoopOptions lo;
    lo.stimulation = c == protocol::Condition::feedback ? StimulationMode::feedback
                                                        : StimulationMode::baseline;
    lo.gain_scale = gain_scale;
    return std::make_unique<SimSession>(s1(), so, lo);
  };
  return run_protocol(s1(), plan, factory);
}

struct Protocols {
  ProtocolResult k03 = erect_protocol(0.3, 21);
  ProtocolResult k1 = erect_protocol(1.0, 21);
  ProtocolResult k10 = erect_protocol(10.0, 21);
};
const Protocols& protocols() {
  static const Protocols p;
  return p;
}

double mean_quiet_rms(const ProtocolResult& r, protocol::Condition c) {
  double sum = 0;
  int n = 0;
  for (const TrialQuiet& t : r.trials) {
    if (t.condition != c) continue;
    sum += t.quiet_cop_rms_mm;
    ++n;
  }
  return n ? sum / n : 0.0;
}

// Feedback minus baseline of one measure over the RI and LE pulls, cycle i of baseline paired
// with cycle i of feedback (seed 001 §2.9's pairing), pooled over the two ML directions.
std::vector<double> ml_differences(const ProtocolResult& r, double (*measure)(const protocol::CycleRecord&)) {
  std::map<std::pair<PullDirection, std::size_t>, std::pair<double, double>> pairs;
  std::map<std::pair<PullDirection, std::size_t>, int> seen;
  for (const protocol::CycleRecord& c : r.record.cycles) {
    if (c.fell || (c.direction != PullDirection::ri && c.direction != PullDirection::le)) continue;
    auto& p = pairs[{c.direction, c.cycle}];
    (c.controller == protocol::Condition::baseline ? p.first : p.second) = measure(c);
    seen[{c.direction, c.cycle}] |= c.controller == protocol::Condition::baseline ? 1 : 2;
  }
  std::vector<double> d;
  for (const auto& [key, p] : pairs) {
    if (seen[key] == 3) d.push_back(p.second - p.first);
  }
  return d;
}
double max_cop(const protocol::CycleRecord& c) { return c.measures.max_cop_mm; }

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

// With Table 3's gains the ML controller acts: it changes the CoP excursion of RI and LE
// pulls by a Wilcoxon-significant margin (a controller that outputs nothing, or ignores ML,
// gives differences that are noise). In this subject the change is an increase: the paper's
// directions resist the COM, so the CoP first moves further (the note; README).
TEST(Trial, AtTheProfileGainsFeedbackChangesTheMlExcursionSignificantly) {
  const std::vector<double> d = ml_differences(protocols().k1, max_cop);
  ASSERT_EQ(d.size(), 18u) << "9 RI and 9 LE pairs, none lost to a fall";
  const protocol::WilcoxonResult w = protocol::wilcoxon_signed_rank(d);
  EXPECT_LT(w.p_value, 0.05) << "median difference " << median(d) << " mm";
}

// The effect scales with the controller's gain: at 0.3 x Table 3 the ML change of the maximum
// CoP excursion is smaller than at 1 x. (CoP RMSD changes by a fraction of a millimetre at
// both gains in this subject, too little to order; README reports it.)
TEST(Trial, TheMlEffectGrowsWithTheGain) {
  const double e03 = std::fabs(median(ml_differences(protocols().k03, max_cop)));
  const double e1 = std::fabs(median(ml_differences(protocols().k1, max_cop)));
  EXPECT_GT(e1, 2.0 * e03) << "median change of the max CoP excursion";
}

TEST(Trial, SubjectStaysUpAndQuietStandingDoesNotOscillateUnderFeedback) {
  for (const ProtocolResult* r : {&protocols().k03, &protocols().k1}) {
    for (const TrialQuiet& t : r->trials) EXPECT_FALSE(t.fell);
    EXPECT_TRUE(r->record.unsettled.empty());
    const double base = mean_quiet_rms(*r, protocol::Condition::baseline);
    const double fb = mean_quiet_rms(*r, protocol::Condition::feedback);
    EXPECT_GT(base, 0.0);
    EXPECT_LE(fb, 2.0 * base) << "quiet CoP RMS under feedback " << fb << " vs baseline " << base;
  }
}

// Ten times Table 3's gains destabilise this subject's ML loop (hip abductors move the CoP the
// way the error points, so the loop is positive at high frequency: README). The protocol must
// say so: every feedback trial ends in a fall, its pulls are reported as unsettled with that
// reason, and no feedback cycle enters the table, while the baseline cycles are all there.
TEST(Trial, ADestabilisingControllerIsReportedAsFallsNeverAsData) {
  const ProtocolResult& r = protocols().k10;
  std::size_t baseline_cycles = 0, feedback_cycles = 0;
  for (const protocol::CycleRecord& c : r.record.cycles) {
    (c.controller == protocol::Condition::baseline ? baseline_cycles : feedback_cycles) += !c.fell;
  }
  EXPECT_EQ(baseline_cycles, 36u);
  EXPECT_EQ(feedback_cycles, 0u);
  for (const TrialQuiet& t : r.trials) {
    EXPECT_EQ(t.fell, t.condition == protocol::Condition::feedback) << "trial " << t.trial;
  }
  ASSERT_EQ(r.record.unsettled.size(), 36u);
  for (const auto& u : r.record.unsettled) EXPECT_NE(u.reason.find("fell"), std::string::npos);
}

// In a recording for S1, an RI pull raises the PW of r_gm and an LE pull that of l_gm
// (seed 001 Fig. 3 text: a rightward CoP change recruits the right GM).
TEST(Trial, MlPullsRecruitTheGluteusMediusOfThePulledSide) {
  const std::size_t r_gm = static_cast<std::size_t>(s1().find_muscle("r_gm") - s1().muscles.data());
  const std::size_t l_gm = static_cast<std::size_t>(s1().find_muscle("l_gm") - s1().muscles.data());
  const auto run = testing::run_script(
      s1(), parse_command_script("1 stand\n10 pull RI 3\n20 pull LE 3\n", "t"), 28.0,
      testing::sim_options(2), testing::loop_options(StimulationMode::feedback));
  auto peak = [&](std::size_t muscle, double from_s, double to_s) {
    int p = 0;
    for (const TickRecord& r : run.ticks) {
      const double t = to_seconds(r.t);
      if (t >= from_s && t < to_s) p = std::max(p, r.applied_pw_us[muscle]);
    }
    return p;
  };
  const int r_gm_quiet = peak(r_gm, 7.0, 10.0), l_gm_quiet = peak(l_gm, 7.0, 10.0);
  EXPECT_GT(peak(r_gm, 10.0, 12.0), r_gm_quiet) << "RI pull must recruit r_gm";
  EXPECT_GT(peak(l_gm, 20.0, 22.0), l_gm_quiet) << "LE pull must recruit l_gm";
}

}  // namespace
}  // namespace stance::app
