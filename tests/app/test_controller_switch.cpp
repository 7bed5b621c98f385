// Issue 14's bumpless switch on the simulated subject: quiet standing, `controller joint`,
// `controller cop`. Across each switch (from the tick before it to the end of its blend) the
// request before the interlock changes by at most 5 us per channel per tick and the
// interlock clamps nothing; a controller command during a ramp or in `perturbed` is refused
// with its reason code and changes nothing.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "session_helpers.hpp"

namespace stance::app::testing {
namespace {

using config::ControllerMode;

struct Tick {
  TickRecord record;
  std::vector<double> request;
  std::vector<states::Event> events;
};

std::vector<Tick> run(const config::Profile& profile, std::vector<TimedCommand> script,
                      double duration_s, sim::SubjectModel model) {
  sim::SimOptions so = sim_options(1);
  so.model = model;
  std::vector<Tick> ticks;
  run_script(profile, std::move(script), duration_s, so, loop_options(StimulationMode::feedback),
             [&](const SimSession& s) {
               ticks.push_back({s.loop().last(), s.loop().request(), s.loop().events()});
             });
  return ticks;
}

TimedCommand at(double t_s, const char* text) {
  return TimedCommand{from_seconds(t_s), *states::parse_command(text).command, text, 0};
}

const states::Event* find(const std::vector<states::Event>& events, states::ReasonCode code) {
  for (const states::Event& e : events) {
    if (e.why.code == code) return &e;
  }
  return nullptr;
}

struct SwitchStats {
  double max_step_us = 0.0;
  int clamped_ticks = 0;
  int ticks = 0;
  bool blend_ended = false;
};

// From the tick before the switch to the first tick after its blend (or `until`).
SwitchStats across(const std::vector<Tick>& ticks, std::size_t switch_tick, std::size_t until) {
  SwitchStats s;
  for (std::size_t k = switch_tick; k < until && k < ticks.size(); ++k) {
    for (std::size_t i = 0; i < ticks[k].request.size(); ++i) {
      s.max_step_us = std::max(s.max_step_us, std::fabs(ticks[k].request[i] - ticks[k - 1].request[i]));
    }
    s.clamped_ticks += ticks[k].record.clamped ? 1 : 0;
    ++s.ticks;
    if (!ticks[k].record.blending) {
      s.blend_ended = true;
      break;
    }
  }
  return s;
}

std::size_t tick_of(const std::vector<Tick>& ticks, const char* command) {
  for (std::size_t k = 0; k < ticks.size(); ++k) {
    const states::Event* e = find(ticks[k].events, states::ReasonCode::command_controller);
    if (e != nullptr && e->command == command) return k;
  }
  return ticks.size();
}

void expect_bumpless(const char* name, const SwitchStats& s) {
  EXPECT_TRUE(s.blend_ended) << name << ": the blend did not end";
  EXPECT_LE(s.max_step_us, 5.0 + 1e-9) << name;  // 5 us, up to the rounding of the sums
  EXPECT_EQ(s.clamped_ticks, 0) << name;
  std::printf("%s: %d ticks, largest per-tick request change %.3f us, %d clamped\n", name,
              s.ticks, s.max_step_us, s.clamped_ticks);
}

// cop at first, `controller joint` at 5 s, `controller cop` at `back_s`, in quiet standing.
void expect_bumpless_switches(sim::SubjectModel model, double back_s) {
  const config::Profile profile = config::load_profile_by_name("S1");
  const std::vector<Tick> ticks =
      run(profile, {at(0.0, "stand"), at(5.0, "controller joint"), at(back_s, "controller cop")},
          back_s + 3.0, model);
  const std::size_t to_joint = tick_of(ticks, "controller joint");
  const std::size_t to_cop = tick_of(ticks, "controller cop");
  ASSERT_LT(to_joint, ticks.size()) << "controller joint was not accepted";
  ASSERT_LT(to_cop, ticks.size()) << "controller cop was not accepted";
  EXPECT_EQ(ticks[to_joint - 1].record.controller, ControllerMode::cop);
  EXPECT_TRUE(ticks[to_joint].record.blending);
  EXPECT_EQ(ticks[to_joint].record.controller, ControllerMode::joint);
  EXPECT_EQ(ticks[to_joint].record.blend_from, ControllerMode::cop);
  ASSERT_TRUE(ticks[to_joint].record.has_joint_error);
  // The reference is the posture measured on entry: the first error is zero.
  for (double e : ticks[to_joint].record.joint_error_rad) EXPECT_EQ(e, 0.0);
  EXPECT_TRUE(ticks[to_cop].record.blending);
  EXPECT_EQ(ticks[to_cop].record.controller, ControllerMode::cop);
  EXPECT_EQ(ticks[to_cop].record.blend_from, ControllerMode::joint);
  EXPECT_FALSE(ticks[to_cop].record.has_joint_error);

  const SwitchStats first = across(ticks, to_joint, to_cop);
  const SwitchStats second = across(ticks, to_cop, ticks.size());
  if (first.blend_ended) expect_bumpless("cop -> joint", first);
  else {  // switched back mid-blend: the whole joint phase is the window
    EXPECT_LE(first.max_step_us, 5.0 + 1e-9) << "cop -> joint";
    EXPECT_EQ(first.clamped_ticks, 0) << "cop -> joint";
    std::printf("cop -> joint (back mid-blend): %d ticks, largest per-tick request change %.3f us, "
                "%d clamped\n", first.ticks, first.max_step_us, first.clamped_ticks);
  }
  expect_bumpless("joint -> cop", second);
  for (std::size_t k = to_joint - 1; k < to_cop + static_cast<std::size_t>(second.ticks); ++k) {
    ASSERT_EQ(ticks[k].record.state, states::State::stand) << "t = " << to_seconds(ticks[k].record.t);
  }
}

TEST(ControllerSwitch, CopJointCopIsBumplessOnRung1) {
  expect_bumpless_switches(sim::SubjectModel::two_plane, 5.4);
}

TEST(ControllerSwitch, CopJointCopIsBumplessOnRung2) {
  expect_bumpless_switches(sim::SubjectModel::three_d, 5.4);
}

// The whole cop -> joint blend, until the request follows the joint controller alone.
TEST(ControllerSwitch, AFullBlendToJointEndsWithoutABumpOnRung2) {
  const config::Profile profile = config::load_profile_by_name("S1");
  const std::vector<Tick> ticks =
      run(profile, {at(0.0, "stand"), at(5.0, "controller joint")}, 8.0, sim::SubjectModel::three_d);
  const std::size_t to_joint = tick_of(ticks, "controller joint");
  ASSERT_LT(to_joint, ticks.size());
  const SwitchStats s = across(ticks, to_joint, ticks.size());
  expect_bumpless("cop -> joint, full blend", s);
  EXPECT_GE(s.ticks, static_cast<int>(profile.control.blend_s * profile.control.rate_hz));
}

// A profile in joint mode: the joint controller takes over when the loop closes after the
// rise, from the CoP controller's baseline, about the posture measured at that tick.
TEST(ControllerSwitch, AJointProfileBlendsInWhenTheLoopCloses) {
  config::Profile profile = config::load_profile_by_name("S1");
  profile.control.mode = ControllerMode::joint;
  const std::vector<Tick> ticks = run(profile, {at(0.0, "stand")}, 5.0, sim::SubjectModel::two_plane);
  std::size_t first = ticks.size();
  for (std::size_t k = 0; k < ticks.size() && first == ticks.size(); ++k) {
    if (ticks[k].record.controller == ControllerMode::joint) first = k;
  }
  ASSERT_LT(first, ticks.size()) << "the joint controller never ran";
  EXPECT_TRUE(ticks[first].record.closed_loop);
  EXPECT_FALSE(ticks[first - 1].record.closed_loop) << "it starts when the loop closes";
  EXPECT_GE(to_seconds(ticks[first].record.t), profile.control.sit_to_stand_s);
  EXPECT_TRUE(ticks[first].record.blending);
  EXPECT_EQ(ticks[first].record.blend_from, ControllerMode::cop);
  for (double e : ticks[first].record.joint_error_rad) EXPECT_EQ(e, 0.0);
  const SwitchStats s = across(ticks, first, ticks.size());
  EXPECT_LE(s.max_step_us, 5.0 + 1e-9);
  EXPECT_EQ(s.clamped_ticks, 0);
}

TEST(ControllerSwitch, RefusedDuringARampAndInPerturbedChangingNothing) {
  const config::Profile profile = config::load_profile_by_name("S1");
  const std::vector<TimedCommand> script{at(0.0, "stand"), at(1.0, "controller joint"),
                                         at(5.0, "pull FO"), at(5.2, "controller joint")};
  const std::vector<Tick> with = run(profile, script, 6.0, sim::SubjectModel::two_plane);
  const std::vector<Tick> without =
      run(profile, {at(0.0, "stand"), at(5.0, "pull FO")}, 6.0, sim::SubjectModel::two_plane);
  ASSERT_EQ(with.size(), without.size());
  int refusals = 0;
  for (std::size_t k = 0; k < with.size(); ++k) {
    if (const states::Event* e = find(with[k].events, states::ReasonCode::refused_not_quiet)) {
      ++refusals;
      EXPECT_EQ(e->kind, states::Event::Kind::refused);
      EXPECT_EQ(e->command, "controller joint");
      if (refusals == 1) {
        EXPECT_TRUE(with[k].record.ramp);
        EXPECT_NE(e->why.text.find("sit-to-stand ramp"), std::string::npos) << e->why.text;
      } else {
        EXPECT_EQ(with[k].record.state, states::State::perturbed);
      }
    }
    // Nothing else differs: the same stimulation, the same controller, tick by tick.
    EXPECT_EQ(with[k].record.applied_pw_us, without[k].record.applied_pw_us) << "tick " << k;
    EXPECT_EQ(with[k].request, without[k].request) << "tick " << k;
    EXPECT_EQ(with[k].record.controller, ControllerMode::cop);
    EXPECT_EQ(with[k].record.state, without[k].record.state);
  }
  EXPECT_EQ(refusals, 2);
}

}  // namespace
}  // namespace stance::app::testing
