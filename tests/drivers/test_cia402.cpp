// CiA 402 power state machine, controlword commands and profile torque mode, against the
// bit patterns of CiA 402 (statusword Table 30, controlword Table 28).
#include <gtest/gtest.h>

#include "drivers/socketcan/candump_format.hpp"
#include "drivers/socketcan/cia402.hpp"

namespace stance::can::cia402 {
namespace {

TEST(Statusword, CiaPatternsDecodeToStates) {
  EXPECT_EQ(decode_statusword(0x0000), PowerState::not_ready_to_switch_on);
  EXPECT_EQ(decode_statusword(0x0040), PowerState::switch_on_disabled);
  EXPECT_EQ(decode_statusword(0x0250), PowerState::switch_on_disabled);  // remote + voltage
  EXPECT_EQ(decode_statusword(0x0021), PowerState::ready_to_switch_on);
  EXPECT_EQ(decode_statusword(0x0231), PowerState::ready_to_switch_on);
  EXPECT_EQ(decode_statusword(0x0023), PowerState::switched_on);
  EXPECT_EQ(decode_statusword(0x0027), PowerState::operation_enabled);
  EXPECT_EQ(decode_statusword(0x0637), PowerState::operation_enabled);  // target reached
  EXPECT_EQ(decode_statusword(0x0007), PowerState::quick_stop_active);
  EXPECT_EQ(decode_statusword(0x000F), PowerState::fault_reaction_active);
  EXPECT_EQ(decode_statusword(0x0008), PowerState::fault);
  EXPECT_EQ(decode_statusword(0x0218), PowerState::fault);
  EXPECT_FALSE(decode_statusword(0x0001));  // ready bit without quick-stop bit: no state
  EXPECT_FALSE(decode_statusword(0x0003));
  for (int s = 0; s <= static_cast<int>(PowerState::fault); ++s) {
    const auto p = static_cast<PowerState>(s);
    EXPECT_EQ(decode_statusword(encode_statusword(p)), p) << to_string(p);
  }
}

TEST(Controlword, CommandsFromCiaTable) {
  using controlword::disable_voltage, controlword::enable_operation, controlword::fault_reset,
      controlword::quick_stop, controlword::shutdown, controlword::switch_on;
  EXPECT_EQ(shutdown, 0x0006);
  EXPECT_EQ(switch_on, 0x0007);
  EXPECT_EQ(enable_operation, 0x000F);
  EXPECT_EQ(quick_stop, 0x0002);
  EXPECT_EQ(disable_voltage, 0x0000);
  EXPECT_EQ(fault_reset, 0x0080);
  EXPECT_EQ(decode_controlword(0x0006, 0), DriveCommand::shutdown);
  EXPECT_EQ(decode_controlword(0x000E, 0), DriveCommand::shutdown);  // bit 3 don't care
  EXPECT_EQ(decode_controlword(0x0007, 0), DriveCommand::switch_on);
  EXPECT_EQ(decode_controlword(0x000F, 0), DriveCommand::enable_operation);
  EXPECT_EQ(decode_controlword(0x0002, 0), DriveCommand::quick_stop);
  EXPECT_EQ(decode_controlword(0x000B, 0), DriveCommand::quick_stop);
  EXPECT_EQ(decode_controlword(0x0000, 0), DriveCommand::disable_voltage);
  EXPECT_EQ(decode_controlword(0x000D, 0), DriveCommand::disable_voltage);
  EXPECT_EQ(decode_controlword(0x0080, 0x0000), DriveCommand::fault_reset);
  EXPECT_EQ(decode_controlword(0x0080, 0x0080), DriveCommand::none) << "edge, not level";
}

TEST(PowerStateMachine, BringUpAndQuickStop) {
  using P = PowerState;
  using C = DriveCommand;
  P s = next_state(P::not_ready_to_switch_on, C::none, false);
  EXPECT_EQ(s, P::switch_on_disabled);
  s = next_state(s, C::shutdown, false);
  EXPECT_EQ(s, P::ready_to_switch_on);
  s = next_state(s, C::switch_on, false);
  EXPECT_EQ(s, P::switched_on);
  s = next_state(s, C::enable_operation, false);
  EXPECT_EQ(s, P::operation_enabled);
  EXPECT_EQ(next_state(s, C::switch_on, false), P::switched_on);        // 5
  EXPECT_EQ(next_state(s, C::shutdown, false), P::ready_to_switch_on);  // 8
  EXPECT_EQ(next_state(s, C::disable_voltage, false), P::switch_on_disabled);  // 9
  s = next_state(s, C::quick_stop, false);
  EXPECT_EQ(s, P::quick_stop_active);
  EXPECT_EQ(next_state(s, C::enable_operation, false), P::quick_stop_active)
      << "quick stop holds until disable voltage";
  EXPECT_EQ(next_state(s, C::disable_voltage, false), P::switch_on_disabled);
  EXPECT_EQ(next_state(P::switch_on_disabled, C::enable_operation, false), P::switch_on_disabled);
}

TEST(PowerStateMachine, FaultAndReset) {
  using P = PowerState;
  using C = DriveCommand;
  P s = next_state(P::operation_enabled, C::none, true);
  EXPECT_EQ(s, P::fault_reaction_active);
  s = next_state(s, C::none, true);
  EXPECT_EQ(s, P::fault);
  EXPECT_EQ(next_state(s, C::enable_operation, true), P::fault);
  EXPECT_EQ(next_state(s, C::fault_reset, true), P::fault) << "reset refused while present";
  EXPECT_EQ(next_state(s, C::fault_reset, false), P::switch_on_disabled);
}

TEST(PowerStateMachine, ControllerStepsTowardsEnabled) {
  using P = PowerState;
  EXPECT_EQ(controlword_towards_enabled(P::switch_on_disabled), controlword::shutdown);
  EXPECT_EQ(controlword_towards_enabled(P::ready_to_switch_on), controlword::switch_on);
  EXPECT_EQ(controlword_towards_enabled(P::switched_on), controlword::enable_operation);
  EXPECT_EQ(controlword_towards_enabled(P::fault), controlword::fault_reset);
  EXPECT_FALSE(controlword_towards_enabled(P::operation_enabled));
  // Walking the drive's machine with the controller's words reaches operation enabled.
  P s = P::switch_on_disabled;
  std::uint16_t last = 0;
  for (int i = 0; i < 5 && s != P::operation_enabled; ++i) {
    const std::uint16_t cw = *controlword_towards_enabled(s);
    s = next_state(s, decode_controlword(cw, last), false);
    last = cw;
  }
  EXPECT_EQ(s, P::operation_enabled);
}

TEST(DrivePdos, EncodeDecodeAndReject) {
  const auto cmd = decode_command_pdo(frame_from_compact("225#0F00CA00"), 0x25);
  ASSERT_TRUE(cmd) << cmd.error;
  EXPECT_EQ(cmd->controlword, 0x000F);
  EXPECT_EQ(cmd->target_torque, 202);
  EXPECT_FALSE(decode_command_pdo(frame_from_compact("225#0F00CAFF"), 0x25)) << "negative pull";
  EXPECT_FALSE(decode_command_pdo(frame_from_compact("225#0F10CA00"), 0x25)) << "bit 12";
  EXPECT_FALSE(decode_command_pdo(frame_from_compact("225#0F00CA"), 0x25));
  const auto st = decode_status_pdo(frame_from_compact("1A5#3702CA00"), 0x25);
  ASSERT_TRUE(st) << st.error;
  EXPECT_EQ(st->state, PowerState::operation_enabled);
  EXPECT_EQ(st->torque_actual, 202);
  EXPECT_NE(decode_status_pdo(frame_from_compact("1A5#01000000"), 0x25).error.find("no CiA 402"),
            std::string::npos);
}

TEST(ProfileTorque, PlaysSeed001Trapezoid) {
  // S1's FO pull, 3 % of 673 N = 20.2 N on a 100 N rated actuator: 202 per mille, reached in
  // the 100 ms rise (seed 001 §2.6.2) at 2020 per mille per second.
  PullProfile pull{PullDirection::fo, 20.19, {}};
  std::string err;
  const auto plan = plan_torque_pull(pull, 100.0, 3000, err);
  ASSERT_TRUE(plan) << err;
  EXPECT_EQ(plan->peak_permille, 202);
  EXPECT_EQ(plan->rise_slope, 2020u);
  EXPECT_EQ(plan->fall_slope, 2020u);
  EXPECT_EQ(plan->release_after, from_ms(600));
  EXPECT_EQ(plan->total, from_ms(700));
  pull.peak_n = 400.0;
  EXPECT_FALSE(plan_torque_pull(pull, 100.0, 3000, err));
  EXPECT_NE(err.find("over the drive's maximum"), std::string::npos);
  pull.peak_n = 0.01;
  EXPECT_FALSE(plan_torque_pull(pull, 100.0, 3000, err));
  pull.peak_n = 20.0;
  pull.shape.dwell = 0;
  EXPECT_FALSE(plan_torque_pull(pull, 100.0, 3000, err));
}

}  // namespace
}  // namespace stance::can::cia402
