// Seed 000's perturbations on the 3-D subject (issue 13 "Perturbations"): each starts from a
// settled snapshot of the standing model, so outcomes do not depend on order or threads; the
// responses go the way the pushes do and grow with them.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "config/perturbation_set.hpp"
#include "sim/mujoco/perturbation_runner.hpp"
#include "tests/sim_mujoco/mujoco_test_support.hpp"

namespace stance::sim::test {
namespace {

struct Seed000PerturbationsOnS1 : ::testing::Test {
  // S1 on its erect baseline: seed000.toml's maximal excitation cannot hold its 67.5 mm target and
  // hangs on the arms 50 mm inside the base of support (docs/seed000_reconstruction.md), where
  // any forward push topples it; S1 stands 100 mm inside.
  config::Profile p = subject("S1");
  std::vector<safety::ChannelCommand> stim = baseline(p);
  std::unique_ptr<MujocoSubject> settled = standing_3d(p, stim, 6.0, [] {
    SimOptions o;
    o.seed = 3;
    return o;
  }());
  config::PerturbationSet set = config::load_perturbation_set_by_name(
      std::string(STANCE_SOURCE_DIR) + "/config/perturbations/seed000.toml");

  const config::Perturbation& find(const std::string& id) {
    const config::Perturbation* x = set.find(id);
    if (x == nullptr) throw std::invalid_argument("no perturbation " + id);
    return *x;
  }
  std::vector<config::Perturbation> some() {
    std::vector<config::Perturbation> out;
    for (const config::Perturbation& x : set.perturbations) {
      if (x.id.find("/200ms") != std::string::npos || x.kind == config::PerturbationKind::sinusoid) {
        out.push_back(x);
      }
      if (out.size() == 24) break;
    }
    return out;
  }
};

bool same(const PerturbationOutcome& a, const PerturbationOutcome& b) {
  return a.id == b.id && a.fell == b.fell && a.fall_reason == b.fall_reason &&
         a.peak_arm_force_change_n == b.peak_arm_force_change_n &&
         a.peak_com_shift_mm == b.peak_com_shift_mm && a.peak_cop_shift_mm == b.peak_cop_shift_mm;
}

TEST_F(Seed000PerturbationsOnS1, OutcomesAreTheSameInAnyOrderAndOnAnyNumberOfThreads) {
  ASSERT_EQ(settled->truth().phase, SubjectPhase::standing) << settled->truth().fall_reason;
  const std::vector<config::Perturbation> forward = some();
  ASSERT_GE(forward.size(), 8u);
  std::vector<config::Perturbation> backward(forward.rbegin(), forward.rend());
  const auto a = run_perturbations(*settled, forward, set.recovery_s, stim);
  PerturbationRunOptions two;
  two.threads = 2;
  const auto b = run_perturbations(*settled, backward, set.recovery_s, stim, two);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_TRUE(same(a[i], b[a.size() - 1 - i])) << a[i].id;
  }
}

TEST_F(Seed000PerturbationsOnS1, ThePushMovesTheBodyItsWayAndABiggerPushMovesItMore) {
  const std::string base = "segment-and-com/thorax/";
  const auto r = run_perturbations(
      *settled,
      {find(base + "backward/5pct/200ms"), find(base + "backward/10pct/200ms"),
       find(base + "forward/5pct/200ms"), find(base + "left/10pct/200ms")},
      set.recovery_s, stim);
  for (const PerturbationOutcome& o : r) EXPECT_FALSE(o.fell) << o.id << ": " << o.fall_reason;
  // S1 leans on the walker with its centre of mass ~50 mm behind the front of its base of
  // support (as on rung 1), so forward pushes above 5 % BW at the thorax topple it open loop.
  EXPECT_LT(r[0].com_shift_at_peak_mm.x, 0.0);
  // Twice the push: about twice the excursion and the arms' extra force (a linear response
  // this far from falling).
  EXPECT_GT(r[1].peak_com_shift_mm, 1.6 * r[0].peak_com_shift_mm);
  EXPECT_LT(r[1].peak_com_shift_mm, 2.5 * r[0].peak_com_shift_mm);
  EXPECT_GT(r[1].peak_arm_force_change_n, 1.6 * r[0].peak_arm_force_change_n);
  EXPECT_GT(r[2].com_shift_at_peak_mm.x, 0.0);
  EXPECT_GT(r[3].com_shift_at_peak_mm.y, 0.0);
}

TEST_F(Seed000PerturbationsOnS1, RefusesASecondPerturbationWhileOnePlays) {
  const auto s = settled->snapshot();
  ASSERT_TRUE(s->start_perturbation(find("segment-and-com/pelvis/left/10pct/200ms")));
  EXPECT_TRUE(s->perturbation_playing());
  EXPECT_FALSE(s->start_perturbation(find("segment-and-com/pelvis/left/10pct/200ms")));
  s->advance_to(s->now() + from_ms(250));
  EXPECT_FALSE(s->perturbation_playing());
}

}  // namespace
}  // namespace stance::sim::test
