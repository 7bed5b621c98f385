// The stimulator's reports against what was written: device and channel errors, readback.
#include <optional>

#include "fixtures.hpp"
#include "safety/interlock.hpp"
#include "safety/safety_config.hpp"
#include "safety/stimulator_checks.hpp"

namespace stance::safety::testing {
namespace {

class StimulatorCheckTest : public ::testing::Test {
 protected:
  config::Profile profile = small_profile();
  SafetyConfig config = default_safety_config();
  StimulatorChecks checks{config, profile};
  Interlock interlock{profile};
  Sensors s{profile};
  SafetyFlags flags;
  Nanos t = 0;

  // Writes `pw` through the interlock, notes it, and lets the stimulator apply it.
  void write(std::vector<double> pw, bool apply = true) {
    InterlockContext ctx;
    ctx.now = t;
    const SafeStimCommand c = interlock.apply(pw, ctx);
    checks.note_written(c);
    if (apply) s.apply(c);
  }
  void check(const CheckContext& ctx) {
    CheckContext c = ctx;
    c.now = t;
    checks.run(s.stim, c, flags);
  }
  void step(std::vector<double> pw, bool apply = true) {
    t += kTick;
    s.stim.stamp = t;
    check(standing_at(t));
    write(std::move(pw), apply);
  }
};

TEST_F(StimulatorCheckTest, AgreeingReadbackRaisesNothing) {
  for (int i = 0; i < 20; ++i) step({10.0 + i, 40.0});
  EXPECT_FALSE(flags.any_raised()) << flags.active_list();
}

TEST_F(StimulatorCheckTest, OneTickOfLatencyIsAllowedTwoAreNot) {
  step({20.0, 20.0});
  step({20.0, 20.0});
  // The stimulator lags: it still shows the previous command.
  step({30.0, 20.0}, false);
  step({30.0, 20.0}, true);
  EXPECT_FALSE(flags[FlagId::stimulator_readback_mismatch].raised);
  step({36.0, 20.0}, false);
  step({36.0, 40.0}, false);
  step({36.0, 40.0}, false);
  ASSERT_TRUE(flags[FlagId::stimulator_readback_mismatch].raised);
  EXPECT_EQ(flags[FlagId::stimulator_readback_mismatch].why,
            "stimulator channel 13 (r_gs) applied 30 us, commanded 36 us");
}

// A stimulator that echoes the sequence of the command it applied (the CAN stimulator's
// TPDO2) may answer late on a busy bus: its readback is compared with the command it names,
// not taken for a mismatch with the newest one; a wrong value at the named command still is.
TEST_F(StimulatorCheckTest, AReadbackNamingItsCommandIsComparedWithThatCommand) {
  std::vector<SafeStimCommand> sent;
  const auto ramp_step = [&](int i, int age, std::optional<double> wrong_pw) {
    t += kTick;
    s.stim.stamp = t;
    if (static_cast<int>(sent.size()) > age) {
      s.apply(sent[sent.size() - 1 - static_cast<std::size_t>(age)]);
      if (wrong_pw) s.stim.channels[0].applied_pw_us = static_cast<int>(*wrong_pw);
      s.stim.readback_age = age;
    }
    check(standing_at(t));
    InterlockContext ctx;
    ctx.now = t;
    const std::vector<double> pw{10.0 + 2.0 * i, 40.0};
    sent.push_back(interlock.apply(pw, ctx));
    checks.note_written(sent.back());
  };
  for (int i = 0; i < 12; ++i) ramp_step(i, 5, std::nullopt);
  EXPECT_FALSE(flags[FlagId::stimulator_readback_mismatch].raised)
      << flags[FlagId::stimulator_readback_mismatch].why;

  // The same late values, had the device not named their command, are a mismatch.
  t += kTick;
  s.stim.stamp = t;
  s.stim.readback_age = -1;
  check(standing_at(t));
  EXPECT_TRUE(flags[FlagId::stimulator_readback_mismatch].raised);

  ramp_step(12, 5, std::nullopt);  // named again: agrees, the flag's cause is gone
  EXPECT_FALSE(flags[FlagId::stimulator_readback_mismatch].raised);

  // Named, but not what that command asked for.
  ramp_step(13, 5, 99.0);
  ASSERT_TRUE(flags[FlagId::stimulator_readback_mismatch].raised);
  EXPECT_NE(flags[FlagId::stimulator_readback_mismatch].why.find("applied 99 us"),
            std::string::npos)
      << flags[FlagId::stimulator_readback_mismatch].why;
}

TEST_F(StimulatorCheckTest, AmplitudeThatDisagreesIsAMismatch) {
  step({20.0, 20.0});
  step({20.0, 20.0});
  s.stim.channels[1].applied_amplitude_ma = 60.0;
  step({20.0, 20.0}, false);
  EXPECT_EQ(flags[FlagId::stimulator_readback_mismatch].why,
            "stimulator channel 5 (r_te) applied 60.00 mA, commanded 100.00 mA");
}

TEST_F(StimulatorCheckTest, AStaleStatusIsNotComparedWithNewerCommands) {
  step({20.0, 20.0});
  const Nanos stamp = s.stim.stamp;
  for (int i = 0; i < 3; ++i) {
    t += kTick;
    s.stim.stamp = stamp;  // no new status
    check(standing_at(t));
    write({20.0 + 10 * (i + 1), 20.0}, false);
  }
  EXPECT_FALSE(flags[FlagId::stimulator_readback_mismatch].raised);
}

// A CAN stimulator whose keep-alive tripped holds its own baseline and ignores commands: its
// values answer none of them, so they are not called a mismatch (stim_off); link_lost (or
// device_error, once it ramps down) reports it. The same values from a stimulator that says it
// follows the commands are a mismatch.
TEST_F(StimulatorCheckTest, AStimulatorHoldingItsOwnBaselineIsNotComparedWithCommands) {
  step({20.0, 20.0});
  step({40.0, 40.0});
  s.stim.self_holding = true;
  s.stim.link_lost = true;
  for (int i = 0; i < 3; ++i) step({60.0, 60.0}, false);  // it still shows 40 us
  EXPECT_FALSE(flags[FlagId::stimulator_readback_mismatch].raised)
      << flags[FlagId::stimulator_readback_mismatch].why;
  EXPECT_TRUE(flags[FlagId::stimulator_link_lost].raised);
  s.stim.self_holding = false;
  step({60.0, 60.0}, false);
  EXPECT_TRUE(flags[FlagId::stimulator_readback_mismatch].raised);
}

TEST_F(StimulatorCheckTest, ChannelAndDeviceErrors) {
  step({20.0, 20.0});
  s.stim.channels[0].state = ChannelState::electrode_error;
  s.stim.device_error = true;
  step({20.0, 20.0});
  EXPECT_EQ(flags[FlagId::stimulator_channel_error].why,
            "stimulator channel 13 (r_gs) reports an electrode error");
  EXPECT_TRUE(flags[FlagId::stimulator_device_error].raised);
  s.stim.channels[0].state = ChannelState::ok;
  s.stim.device_error = false;
  step({20.0, 20.0});
  EXPECT_FALSE(flags[FlagId::stimulator_channel_error].raised) << "lowers when the report clears";
  s.stim.channels[0].state = ChannelState::off;  // off while commanded 20 us
  step({20.0, 20.0});
  EXPECT_EQ(flags[FlagId::stimulator_channel_error].why,
            "stimulator channel 13 (r_gs) reports off while commanded above 0");
  EXPECT_FALSE(flags[FlagId::stimulator_device_error].raised);
}

// A lost link (bus-off, heartbeat or status missing) is its own flag, held at baseline by
// default: nothing says the stimulator's output is wrong, and zero commanded when the link
// returns would drop a standing subject. A device error stays stim_off, fixed.
TEST_F(StimulatorCheckTest, LostLinkIsNotADeviceErrorAndHoldsTheBaseline) {
  step({20.0, 20.0});
  s.stim.link_lost = true;
  s.stim.link_lost_reason = "stimulator (node 0x10): heartbeat lost (silent for 305 ms, timeout 300 ms)";
  step({20.0, 20.0});
  EXPECT_TRUE(flags[FlagId::stimulator_link_lost].raised);
  EXPECT_EQ(flags[FlagId::stimulator_link_lost].why,
            "link to the stimulator lost: stimulator (node 0x10): heartbeat lost (silent for 305 ms, "
            "timeout 300 ms)");
  EXPECT_FALSE(flags[FlagId::stimulator_device_error].raised);
  EXPECT_EQ(default_action(FlagId::stimulator_link_lost), FaultAction::hold_baseline);
  EXPECT_EQ(default_action(FlagId::stimulator_device_error), FaultAction::stim_off);
  EXPECT_TRUE(action_is_fixed(FlagId::stimulator_device_error));
  EXPECT_FALSE(action_is_fixed(FlagId::stimulator_link_lost)) << "a site may raise it";
  s.stim.link_lost = false;
  step({20.0, 20.0});
  EXPECT_FALSE(flags[FlagId::stimulator_link_lost].raised);
}

TEST_F(StimulatorCheckTest, SeatedAtZeroChannelProblemsAreLeftToThePreStandChecks) {
  s.stim.channels[1].state = ChannelState::electrode_error;
  s.stim.channels[0].channel = 14;  // the map differs too
  for (int i = 0; i < 5; ++i) {
    t += kTick;
    s.stim.stamp = t;
    check(seated_at(t));
    write({0.0, 0.0}, false);
  }
  EXPECT_FALSE(flags.any_raised()) << flags.active_list();
  t += kTick;
  s.stim.stamp = t;
  check(standing_at(t));  // standing: the same reports are faults
  EXPECT_TRUE(flags[FlagId::stimulator_channel_error].raised);
  EXPECT_EQ(flags[FlagId::stimulator_readback_mismatch].why,
            "stimulator reports channel 14 where channel 13 was commanded");
}

TEST_F(StimulatorCheckTest, SeatedButStimulatingIsChecked) {
  step({20.0, 20.0});
  t += kTick;
  s.stim.stamp = t;
  s.stim.channels[0].applied_pw_us = 200;  // seated, and the stimulator says it stimulates
  check(seated_at(t));
  EXPECT_TRUE(flags[FlagId::stimulator_readback_mismatch].raised);
}

}  // namespace
}  // namespace stance::safety::testing
