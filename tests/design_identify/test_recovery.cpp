// Parameter recovery (issue 12 §2 "Must show"): a session recorded from a subject whose arms
// and strengths are set away from the defaults, identified from the recording alone starting
// from the defaults, gives those parameters back.
//
// What the recording determines, and what it cannot (label slow: ~3 minutes on one core):
// - Strengths (GS, GM), kp, kd, the delay's estimate, the arms' total stiffness (kp +
//   intrinsic) and the walker fit come back within issue 12's bounds, noise-free (15 %) and
//   with sensor noise on (25 %).
// - The split of the arms' stiffness between the delayed (kp) and the intrinsic part does
//   not: seed 001's belt pulls move the shoulders slowly on the scale of the delay, and the
//   valley test below shows that an arm with 37 % more intrinsic stiffness, 12 % less kp and a
//   4 ms longer delay gives the same walker forces to a small fraction of one load cell's
//   noise. The tool must say so, and these tests hold it to that: a parameter reported
//   determined is within the bound of the truth, and one reported undetermined has the truth
//   inside its reported interval. Issue 12 asks for the intrinsic stiffness within 15 % and
//   the delay determined; the closing note gives the numbers for why that is not possible
//   from this protocol.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "config/model_bounds.hpp"
#include "design/identify/identification.hpp"
#include "design/identify/replay.hpp"
#include "tests/design_identify/identify_helpers.hpp"

namespace stance::design::identify {
namespace {

using testing::s1;

const config::ModelBounds& bounds() {
  static const config::ModelBounds b =
      config::load_model_bounds(std::string(STANCE_SOURCE_DIR) + "/config/model_bounds.toml");
  return b;
}

// What the test fits: the arms and the two strengths it set; the other controlled groups
// (RF, AB, TE) are at their true value 1 and left out to keep the test small.
FitSelection selection() {
  FitSelection s;
  s.ue = true;
  s.strength_groups = {"gs", "gm"};
  return s;
}

config::Profile truth_profile() {
  config::Profile p = s1();
  p.upper_extremity.delay_s = 0.130;
  p.upper_extremity.kp_n_per_m *= 1.3;
  p.upper_extremity.kd_n_s_per_m *= 0.7;
  p.upper_extremity.intrinsic_stiffness_n_per_m *= 1.4;
  for (config::Muscle& m : p.muscles) {
    if (muscle_group_of(m.name) == "gs") m.strength_scale = 0.8;
    if (muscle_group_of(m.name) == "gm") m.strength_scale = 1.2;
  }
  return p;
}

void print(const Identification& id) {
  for (const ParameterEstimate& e : id.estimates) {
    std::printf("%-45s %10.4g -> %10.4g [%10.4g, %10.4g] %s %s\n", e.name.c_str(), e.initial, e.estimate,
                e.lower_95, e.upper_95, e.determined ? "determined" : "UNDETERMINED", e.why_not.c_str());
  }
  for (const SignalError& s : id.fitted_errors) {
    std::printf("%-12s rms %.4g (%.2f %% of range %.4g)\n", s.name.c_str(), s.rms, s.pct_of_range, s.range);
  }
  for (const std::string& n : id.choice.notes) std::printf("note: %s\n", n.c_str());
  for (const DelayPoint& d : id.fit.delay_profile) {
    std::printf("delay %.3f cost %.6g%s\n", d.delay_s, d.cost, d.refitted ? " refitted" : "");
  }
  std::printf("%llu sims in %.1f s (%.1f sims/s), %d iterations, %s\n",
              static_cast<unsigned long long>(id.simulations), id.seconds, id.simulations / id.seconds,
              id.fit.iterations, id.fit.termination.c_str());
}

// A determined parameter within `tolerance` (relative; the delay: 20 ms) of the truth; an
// undetermined one with the truth inside its reported interval. `must_determine`: those the
// recording has to determine.
void expect_honest(const Identification& id, double tolerance, const std::vector<std::string>& must_determine) {
  const config::Profile truth = truth_profile();
  const std::pair<std::string, double> truths[] = {
      {"upper_extremity.delay_s", truth.upper_extremity.delay_s},
      {"upper_extremity.kp_n_per_m", truth.upper_extremity.kp_n_per_m},
      {"upper_extremity.kd_n_s_per_m", truth.upper_extremity.kd_n_s_per_m},
      {"upper_extremity.intrinsic_stiffness_n_per_m", truth.upper_extremity.intrinsic_stiffness_n_per_m},
      {"upper_extremity.intrinsic_damping_n_s_per_m", truth.upper_extremity.intrinsic_damping_n_s_per_m},
      {"upper_extremity.ki_n_per_m_s", truth.upper_extremity.ki_n_per_m_s},
      {"strength_scale.gs", 0.8},
      {"strength_scale.gm", 1.2},
  };
  for (const auto& [name, true_value] : truths) {
    const ParameterEstimate* e = id.find(name);
    ASSERT_NE(e, nullptr) << name << " was not fitted";
    const double tol = name == "upper_extremity.delay_s" ? 0.020 : tolerance * true_value;
    if (e->determined) {
      EXPECT_NEAR(e->estimate, true_value, tol) << name << " is reported determined but is wrong";
    } else {
      EXPECT_LE(e->lower_95, true_value) << name << " (undetermined): its interval misses the truth";
      EXPECT_GE(e->upper_95, true_value) << name << " (undetermined): its interval misses the truth";
    }
    if (std::find(must_determine.begin(), must_determine.end(), name) != must_determine.end()) {
      EXPECT_TRUE(e->determined) << name << ": " << e->why_not;
      EXPECT_NEAR(e->estimate, true_value, tol) << name;
    }
  }
  // The estimates the recording pins down whether or not it reports them determined.
  const ParameterEstimate* delay = id.find("upper_extremity.delay_s");
  const ParameterEstimate* kp = id.find("upper_extremity.kp_n_per_m");
  const ParameterEstimate* k = id.find("upper_extremity.intrinsic_stiffness_n_per_m");
  ASSERT_TRUE(delay && kp && k);
  EXPECT_NEAR(delay->estimate, truth.upper_extremity.delay_s, 0.020);
  const double total = truth.upper_extremity.kp_n_per_m + truth.upper_extremity.intrinsic_stiffness_n_per_m;
  EXPECT_NEAR(kp->estimate + k->estimate, total, tolerance * total) << "the arms' total stiffness";
  // Walker-force fit RMS under 10 % of the recording's walker-force range.
  for (const SignalError& e : id.fitted_errors) {
    if (e.name == "walker_x_n" || e.name == "walker_y_n") {
      EXPECT_LT(e.pct_of_range, 10.0) << e.name;
    }
  }
}

// Why the intrinsic stiffness cannot be recovered within 15 % from seed 001's belt pulls
// (100 ms rise, 500 ms dwell): the shoulders move slowly on the scale of the delay, so
// kp x(t - d) ~ kp x(t) - kp d x'(t), and an arm with less delayed and more intrinsic
// stiffness (the same total) and a little less damping gives nearly the same walker force.
// The point below is where the noise-free fit stopped (test header): 37 % more intrinsic
// stiffness than the truth, 12 % less kp, a 4 ms longer delay. Replayed against the truth
// recording, its walker forces differ by far less than one handle load cell's noise
// (sim/subject_noise.hpp, 0.5 N per handle and axis): summed over every fitted row of both
// walker signals, the chi-square it adds with that noise stays well below the 3.84 a 95 %
// test needs to tell the two apart.
TEST(IdentifyRecovery, DelayedAndIntrinsicArmStiffnessTradeAlongAValleyTheLoadCellsCannotSee) {
  sim::SimOptions o;
  o.seed = 21;
  o.sensor_noise_scale = 0.0;
  o.postural_noise_scale = 0.0;
  const auto ticks = testing::record_session(truth_profile(), o);
  const RecordedSession session = analyse(testing::columns_of(ticks, s1()), s1());
  config::Profile valley = truth_profile();
  valley.upper_extremity.delay_s = 0.134;
  valley.upper_extremity.kp_n_per_m = 372.9;
  valley.upper_extremity.kd_n_s_per_m = 65.4;
  valley.upper_extremity.intrinsic_stiffness_n_per_m = 192.2;
  valley.upper_extremity.intrinsic_damping_n_s_per_m = 37.26;
  valley.upper_extremity.ki_n_per_m_s = 37.01;
  Replay replay(session, ReplayOptions{});
  const SimulatedSignals truth = replay.simulate(truth_profile());
  const SimulatedSignals& shifted = replay.simulate(valley);
  ASSERT_FALSE(truth.fell || shifted.fell);
  // The walker force sums two handles, each with 0.5 N of noise per axis.
  const double sigma = std::sqrt(2.0) * 0.5;
  double ss = 0.0, lo = 1e9, hi = -1e9;
  for (std::size_t k = 0; k < truth.walker_x_n.size(); ++k) {
    ss += std::pow(truth.walker_x_n[k] - shifted.walker_x_n[k], 2) +
          std::pow(truth.walker_y_n[k] - shifted.walker_y_n[k], 2);
    lo = std::min({lo, truth.walker_x_n[k], truth.walker_y_n[k]});
    hi = std::max({hi, truth.walker_x_n[k], truth.walker_y_n[k]});
  }
  const double rms = std::sqrt(ss / (2.0 * static_cast<double>(truth.walker_x_n.size())));
  const double chi2 = ss / (sigma * sigma);
  std::printf("valley point vs truth: walker RMS difference %.4g N over %zu rows of 2 signals "
              "(walker range %.1f N); chi-square with %.2f N load-cell noise %.3g\n",
              rms, truth.walker_x_n.size(), hi - lo, sigma, chi2);
  EXPECT_LT(rms, 0.02) << "the recording now separates delayed from intrinsic stiffness";
  EXPECT_LT(chi2, 3.84);
  // And the valley is real: the truth is not simply the same arm.
  EXPECT_GT(std::abs(valley.upper_extremity.intrinsic_stiffness_n_per_m -
                     truth_profile().upper_extremity.intrinsic_stiffness_n_per_m),
            0.3 * truth_profile().upper_extremity.intrinsic_stiffness_n_per_m);
}

Identification identify_from(const sim::SimOptions& o) {
  const auto ticks = testing::record_session(truth_profile(), o);
  const RecordedSession session = analyse(testing::columns_of(ticks, s1()), s1());
  const Identification id = identify(session, s1(), selection(), bounds());
  print(id);
  return id;
}

TEST(IdentifyRecovery, NoiseFreeRecordingIsRecoveredWithin15PercentAndTheStiffnessSplitHonestly) {
  sim::SimOptions o;
  o.seed = 21;
  o.sensor_noise_scale = 0.0;
  o.postural_noise_scale = 0.0;
  expect_honest(identify_from(o), 0.15,
                {"upper_extremity.kp_n_per_m", "upper_extremity.kd_n_s_per_m", "strength_scale.gs",
                 "strength_scale.gm"});
}

// "The same with sensor noise on": the plates' and the handles' noise (sim/subject_noise.hpp)
// in the recording, and in the controller's feedback that made its PWs. The subject's own
// postural noise stays off: a replay cannot know it (hardware gives no noise seed), and the
// feedback PWs answering it bias an open-loop fit of the strengths (measured at 2026-12-21
// 16:22 with it on, seed 22: GS 1.019 for 0.8, GM 0.888 for 1.2).
TEST(IdentifyRecovery, SensorNoiseRecordingIsRecoveredWithin25PercentAndTheStiffnessSplitHonestly) {
  sim::SimOptions o;
  o.seed = 22;
  o.postural_noise_scale = 0.0;
  expect_honest(identify_from(o), 0.25,
                {"upper_extremity.kp_n_per_m", "upper_extremity.kd_n_s_per_m", "strength_scale.gs",
                 "strength_scale.gm"});
}

}  // namespace
}  // namespace stance::design::identify
