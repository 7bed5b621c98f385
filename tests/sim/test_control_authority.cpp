// The feedback controller must matter: driving each controlled muscle of S1 from its baseline
// toward p_max (what seed 001 eq 8 does as |C| grows to 1) changes the CoP measurably, and each muscle
// moves the body the way design.md's direction table uses it.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "sim/world.hpp"
#include "tests/sim/sim_test_support.hpp"

namespace stance::sim {
namespace {

using test::cop_from_plates;
using test::subject;

struct Effect {
  Vec2 peak_cop{};  // signed, largest magnitude per axis, m
  Vec2 com_shift{};  // after 1 s, m
};

// Baseline, then the named muscles (by "<side>_<abbrev>" prefix) to eq 8's
// p_norm + c (p_max - p_norm) for 1 s.
Effect drive(const std::vector<std::string>& names, double c = 1.0) {
  const config::Profile p = subject("S1");
  World w(p, test::quiet_options());
  const auto base = test::baseline(p);
  test::stand(w, base, from_seconds(10.0));
  const Vec2 cop0 = cop_from_plates(w.plates(), p.plates);
  const Vec3 com0 = w.truth().com_m;
  const auto driven = test::commands(p, [&](const config::Muscle& m) {
    for (const std::string& n : names) {
      if (m.name.rfind(n, 0) == 0) {
        return static_cast<int>(std::lround(m.p_norm_us + c * (m.p_max_us - m.p_norm_us)));
      }
    }
    return m.p_norm_us;
  });
  Effect e;
  const Nanos start = w.now();
  while (w.now() < start + from_seconds(1.0)) {
    w.advance_to(w.now() + from_ms(10));
    w.apply_stimulation(driven);
    const Vec2 cop = cop_from_plates(w.plates(), p.plates);
    if (std::abs(cop.x - cop0.x) > std::abs(e.peak_cop.x)) e.peak_cop.x = cop.x - cop0.x;
    if (std::abs(cop.y - cop0.y) > std::abs(e.peak_cop.y)) e.peak_cop.y = cop.y - cop0.y;
    EXPECT_FALSE(w.truth().fallen) << w.truth().fall_reason;
  }
  e.com_shift = {w.truth().com_m.x - com0.x, w.truth().com_m.y - com0.y};
  std::string label;
  for (const std::string& n : names) label += n + " ";
  std::printf("S1 %sat C = %.1f for 1 s: peak CoP change (%+.1f, %+.1f) mm, COM shift (%+.1f, "
              "%+.1f) mm\n",
              label.c_str(), c, e.peak_cop.x * 1e3, e.peak_cop.y * 1e3, e.com_shift.x * 1e3,
              e.com_shift.y * 1e3);
  return e;
}

TEST(SimControlAuthority, PlantarflexorsShiftTheCopAndPushTheBodyBack) {
  // Direction -1 in AP: recruited for a forward CoP, to bring the body back.
  const Effect e = drive({"r_gs", "l_gs"});
  EXPECT_GT(e.peak_cop.x, 5e-3) << "ankle moment moves the CoP at once";
  EXPECT_LT(e.com_shift.x, -5e-3) << "and then the body backward";
}

TEST(SimControlAuthority, HipFlexorsAndTrunkExtensorsAreMeasurable) {
  const Effect rf = drive({"r_rf", "l_rf"});
  const Effect te = drive({"r_te", "l_te"});
  EXPECT_GT(std::abs(rf.peak_cop.x), 1e-3);
  EXPECT_GT(std::abs(te.peak_cop.x), 1e-3);
  EXPECT_GT(rf.com_shift.x, 0.0) << "hip flexion brings the body forward (direction +1)";
  EXPECT_LT(te.com_shift.x, 0.0) << "trunk extension brings it back (direction -1)";
}

TEST(SimControlAuthority, HipAbductorsAndAdductorsShiftTheLoadBetweenTheFeet) {
  // design.md: a rightward CoP recruits r_gm, l_am, l_ab (direction +1), which must move the
  // body left; the opposite set moves it right.
  // At full range they would move the body 10 cm within a second (ML is the compliant plane);
  // a third of the range shows the effect without reaching the edge of the base of support.
  const Effect left_set = drive({"r_gm", "l_ab"}, 0.3);
  const Effect right_set = drive({"l_gm", "r_ab"}, 0.3);
  EXPECT_GT(std::abs(left_set.peak_cop.y), 10e-3);
  EXPECT_GT(left_set.com_shift.y, 10e-3);
  EXPECT_LT(right_set.com_shift.y, -10e-3);
  // Hip abductor/adductor moments load one foot at once (Winter's load/unload mechanism):
  // the set that moves the body left first loads the right foot.
  EXPECT_LT(left_set.peak_cop.y, 0.0);
}

// Why Table 3's gains times 3 or 10 destabilise S1's ML loop (docs/seed001_reproduction.md,
// finding 4): a hip-abductor set moves the CoP at once in the direction that recruited it
// (the first test above), so around the controller the fast path is positive feedback. Its
// loop gain is the controller's gain for a sudden CoP change, Kp (1 + a N) (eq 5 plus eq 6's
// first sample, a = T_D / (T_D + N dt)), times the CoP change per unit C within the first
// 150 ms, before the body answers. Above 1 the loop runs away whatever the delays; the gain
// scan measured no falls at K = 1 and 11 of 12 feedback trials falling at K = 3. If a change
// to the simulated subject moves this boundary, that finding must be measured again.
TEST(SimControlAuthority, FastMlLoopGainCrossesOneBetweenTableThreeAndThreeTimesIt) {
  const config::Profile p = subject("S1");
  World w(p, test::quiet_options());
  test::stand(w, test::baseline(p), from_seconds(10.0));
  const Vec2 cop0 = cop_from_plates(w.plates(), p.plates);
  constexpr double kC = 0.2;  // C_ml = +0.2: eq 8 gives r_gm and l_ab a fifth of their range
  const auto driven = test::commands(p, [&](const config::Muscle& m) {
    if (m.name == "r_gm" || m.name == "l_ab") {
      return static_cast<int>(std::lround(m.p_norm_us + kC * (m.p_max_us - m.p_norm_us)));
    }
    return m.p_norm_us;
  });
  double peak_dy_mm = 0.0;
  const Nanos start = w.now();
  while (w.now() < start + from_ms(150)) {
    w.advance_to(w.now() + from_ms(10));
    w.apply_stimulation(driven);
    const double dy = (cop_from_plates(w.plates(), p.plates).y - cop0.y) * 1e3;
    if (std::abs(dy) > std::abs(peak_dy_mm)) peak_dy_mm = dy;
  }
  // C_ml > 0 is what a CoP right of the target (negative y) asks for; the CoP goes further right.
  ASSERT_LT(peak_dy_mm, 0.0);
  const double cop_per_unit_c_mm = -peak_dy_mm / kC;
  const config::PidGains& g = p.gains_ml;
  const double dt = 1.0 / p.control.rate_hz;
  const double td = g.kd / g.kp;
  const double a = td / (td + g.n * dt);
  const double fast_gain_per_mm = g.kp * (1.0 + a * g.n);
  const double loop_k1 = fast_gain_per_mm * cop_per_unit_c_mm;
  std::printf("S1 ML: CoP %.1f mm per unit C within 150 ms; fast loop gain %.2f at K = 1, %.2f at "
              "K = 3, %.2f at K = 10\n",
              cop_per_unit_c_mm, loop_k1, 3.0 * loop_k1, 10.0 * loop_k1);
  EXPECT_LT(loop_k1, 1.0) << "Table 3's gains keep the fast loop below one";
  EXPECT_GT(3.0 * loop_k1, 1.0) << "three times them do not";
}

}  // namespace
}  // namespace stance::sim
