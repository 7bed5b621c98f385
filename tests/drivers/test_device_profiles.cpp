// stance's own profiles (docs/can_protocol.md): stimulator, sensor node, e-stop node and the
// controller's state PDO. The byte vectors were worked out by hand (with an independent
// Python computation of the bit packing and the CRC) from the documented tables.
#include <gtest/gtest.h>

#include <vector>

#include "drivers/socketcan/candump_format.hpp"
#include "drivers/socketcan/controller_state.hpp"
#include "drivers/socketcan/crc8.hpp"
#include "drivers/socketcan/estop_protocol.hpp"
#include "drivers/socketcan/sensor_protocol.hpp"
#include "drivers/socketcan/stim_protocol.hpp"

namespace stance::can {
namespace {

NetworkLayout layout22() {
  NetworkLayout l;
  l.stim_channels = 22;
  return l;
}

CanFrame f(const char* text) { return frame_from_compact(text); }

TEST(StimCommand, HandBuiltFrameDecodes) {
  // group 0, sequence 1: ch1 250 us / 20.0 mA, ch2 off, ch3 37 us / 100.0 mA.
  const auto c = stim::decode_command(layout22(), f("210#10FAC8000050823E"), false);
  ASSERT_TRUE(c) << c.error;
  EXPECT_EQ(c->group, 0);
  EXPECT_EQ(c->sequence, 1);
  EXPECT_EQ(c->channel[0].pw_us, 250);
  EXPECT_EQ(c->channel[0].amplitude_da, 200);
  EXPECT_EQ(c->channel[1].pw_us, 0);
  EXPECT_EQ(c->channel[2].pw_us, 37);
  EXPECT_EQ(c->channel[2].amplitude_da, 1000);
  EXPECT_TRUE(same_wire_content(stim::encode_command(layout22(), *c, false),
                                f("210#10FAC8000050823E")));
  // The same bytes on 0x310 are a keep-alive baseline, not a command.
  EXPECT_TRUE(stim::decode_command(layout22(), f("310#10FAC8000050823E"), true));
  EXPECT_FALSE(stim::decode_command(layout22(), f("310#10FAC8000050823E"), false));
}

TEST(StimCommand, MalformedNeverReachesTheStimulator) {
  const NetworkLayout l = layout22();
  EXPECT_NE(stim::decode_command(l, f("210#10FAC800005082"), false).error.find("length 7"),
            std::string::npos);
  // PW 251 us (0xFB) is over the 250 us hardware maximum.
  EXPECT_NE(stim::decode_command(l, f("210#10FBC8000050823E"), false).error.find("hardware maximum"),
            std::string::npos);
  // Amplitude 1001 x 0.1 mA on channel 3 (bits 52-61 = 0x3E9).
  EXPECT_NE(stim::decode_command(l, f("210#10FAC8000050923E"), false).error.find("amplitude"),
            std::string::npos);
  // Reserved bits 62-63.
  EXPECT_NE(stim::decode_command(l, f("210#10FAC800005082FE"), false).error.find("reserved"),
            std::string::npos);
  // Group 8 = channels 25-27 on a 22-channel stimulator.
  EXPECT_NE(stim::decode_command(l, f("210#1800000000000000"), false).error.find("group 8"),
            std::string::npos);
  // Group 7 = channels 22-24: channel 23 does not exist and must be zero.
  EXPECT_TRUE(stim::decode_command(l, f("210#17FAC80000000000"), false));
  EXPECT_NE(stim::decode_command(l, f("210#1700000001000000"), false).error.find("channel 23"),
            std::string::npos);
}

TEST(StimCommand, AllGroupsOfOneWrite) {
  const NetworkLayout l = layout22();
  std::vector<stim::ChannelSetting> s(22);
  s[0] = {250, 200};
  s[21] = {120, stim::amplitude_to_da(20.0)};
  const auto frames = stim::encode_all_groups(l, s, 9, false);
  ASSERT_EQ(frames.size(), 8u);
  const auto last = stim::decode_command(l, frames[7], false);
  ASSERT_TRUE(last) << last.error;
  EXPECT_EQ(last->sequence, 9);
  EXPECT_EQ(last->first_channel(), 22);
  EXPECT_EQ(last->channel[0].pw_us, 120);
  EXPECT_EQ(last->channel[0].amplitude_da, 200);
  EXPECT_EQ(stim::amplitude_to_da(12.49), 124) << "rounded down: never more charge";
  EXPECT_EQ(stim::amplitude_to_da(-1.0), 0);
}

TEST(StimStatus, HandBuiltFrameDecodes) {
  // group 1: ch4 120 us / 20.0 mA ok, ch5 0 / 0 off, ch6 250 us / 100.0 mA electrode error.
  const auto s = stim::decode_status(layout22(), f("190#81870C0000AC8F7E"));
  ASSERT_TRUE(s) << s.error;
  EXPECT_EQ(s->first_channel(), 4);
  EXPECT_EQ(s->channel[0].pw_us, 120);
  EXPECT_EQ(s->channel[0].amplitude_da, 200);
  EXPECT_EQ(s->channel[0].state, ChannelState::ok);
  EXPECT_EQ(s->channel[1].state, ChannelState::off);
  EXPECT_EQ(s->channel[2].pw_us, 250);
  EXPECT_EQ(s->channel[2].state, ChannelState::electrode_error);
  EXPECT_TRUE(same_wire_content(stim::encode_status(layout22(), *s), f("190#81870C0000AC8F7E")));
  EXPECT_FALSE(stim::decode_status(layout22(), f("190#81870C0000AC8F")));
  EXPECT_FALSE(stim::decode_status(layout22(), f("190#8F870C0000AC8F7E")));  // group 15
}

TEST(StimState, ModesAndRejects) {
  const auto s = stim::decode_state(layout22(), f("290#02190A"));
  ASSERT_TRUE(s) << s.error;
  EXPECT_EQ(s->mode, stim::StimMode::keepalive_hold);
  EXPECT_EQ(s->last_sequence, 9);
  EXPECT_TRUE(s->baseline_received);
  EXPECT_EQ(s->rejected, 10);
  EXPECT_FALSE(stim::decode_state(layout22(), f("290#05000000")));
  EXPECT_FALSE(stim::decode_state(layout22(), f("290#050000")));  // mode 5
  EXPECT_FALSE(stim::decode_state(layout22(), f("290#012000")));  // reserved bit 5
}

TEST(Crc8, AutosarCheckValue) {
  const std::uint8_t text[] = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};
  EXPECT_EQ(crc8_h2f(text), 0xDF);
}

TEST(SensorFrame, HandBuiltFrameDecodes) {
  const NetworkLayout l;  // sensor node 0x30: TPDO1 0x1B0
  // Left plate force, sequence 3: Fx 12.3 N, Fy -4.5 N, Fz 336.5 N.
  const auto s = sensor::decode_sensor_frame(l, f("1B0#307B00D3FF250D25"));
  ASSERT_TRUE(s) << s.error;
  EXPECT_EQ(s->index, 0);
  EXPECT_EQ(s->sequence, 3);
  EXPECT_EQ(s->value[0], 123);
  EXPECT_EQ(s->value[1], -45);
  EXPECT_EQ(s->value[2], 3365);
  EXPECT_TRUE(same_wire_content(sensor::encode_sensor_frame(l, *s), f("1B0#307B00D3FF250D25")));
}

TEST(SensorFrame, MalformedIsRejected) {
  const NetworkLayout l;
  EXPECT_NE(sensor::decode_sensor_frame(l, f("1B0#307B00D3FF250D26")).error.find("CRC"),
            std::string::npos);
  EXPECT_NE(sensor::decode_sensor_frame(l, f("1B0#307B00D3FF250D")).error.find("length"),
            std::string::npos);
  EXPECT_NE(sensor::decode_sensor_frame(l, f("1B0#3C000000000000E7")).error.find("unknown index"),
            std::string::npos);
  EXPECT_NE(sensor::decode_sensor_frame(l, f("1B0#31FF7F0000000027")).error.find("over range"),
            std::string::npos);
  EXPECT_NE(sensor::decode_sensor_frame(l, f("1B0#36E80347850000D3")).error.find("beyond +-pi"),
            std::string::npos);
}

TEST(SensorSample, RoundTripAtDocumentedResolution) {
  const NetworkLayout l;
  ForcePlateSample p;
  p.left.wrench = {1.23, -4.56, 336.54, 1.234, -5.678, 0.05};
  p.right.wrench = {-2.0, 3.0, 330.0, -0.5, -4.0, -0.02};
  WalkerSample w;
  w.left = {1.0, -2.0, 30.0};
  w.right = {0.5, 2.0, 29.0};
  JointSample j;
  for (std::size_t i = 0; i < kJointCount; ++i) {
    j.angle[i] = 0.01 * static_cast<double>(i) - 0.03;
    j.velocity[i] = 0.1 * static_cast<double>(i) - 0.4;
  }
  sensor::SampleAssembler a;
  const auto frames = sensor::encode_sample(l, 5, p, w, j);
  int completed = 0;
  for (const CanFrame& fr : frames) {
    const auto d = sensor::decode_sensor_frame(l, fr);
    ASSERT_TRUE(d) << d.error;
    if (a.add(*d, from_ms(10)) != sensor::SampleAssembler::Completed::none) ++completed;
  }
  EXPECT_EQ(completed, 3);
  EXPECT_NEAR(a.plates().left.wrench.fz, 336.5, 1e-9);
  EXPECT_NEAR(a.plates().left.wrench.my, -5.68, 1e-9);
  EXPECT_NEAR(a.plates().right.wrench.mx, -0.5, 1e-9);
  EXPECT_EQ(a.plates().left.stamp, from_ms(10));
  EXPECT_EQ(a.plates().left.sequence, 1u);
  EXPECT_NEAR(a.walker().right.z, 29.0, 1e-9);
  EXPECT_NEAR(a.joints().angle[8], 0.05, 1e-4);
  EXPECT_NEAR(a.joints().velocity[0], -0.4, 1e-3);
  EXPECT_EQ(sensor::to_counts(1e9, 0.1), sensor::kOverRangeHigh);
}

TEST(SensorSample, TornSampleIsNotPublished) {
  const NetworkLayout l;
  sensor::SampleAssembler a;
  const auto s5 = sensor::encode_sample(l, 5, {}, {}, {});
  const auto s6 = sensor::encode_sample(l, 6, {}, {}, {});
  // Frames 0-2 of sample 5, then the whole of sample 6: plates must come from sample 6 only.
  for (int i = 0; i < 3; ++i) a.add(*sensor::decode_sensor_frame(l, s5[i]), 1);
  EXPECT_EQ(a.plates().left.sequence, 0u);
  for (const CanFrame& fr : s6) a.add(*sensor::decode_sensor_frame(l, fr), 2);
  EXPECT_EQ(a.torn(), 1u);
  EXPECT_EQ(a.plates().left.sequence, 1u);
  EXPECT_EQ(a.plates().left.stamp, 2);
}

TEST(EstopState, PressedReleasedAndRejects) {
  const NetworkLayout l;  // e-stop node 0x08
  const auto p = estop::decode_state(l, f("188#01FE07"));
  ASSERT_TRUE(p) << p.error;
  EXPECT_TRUE(p->pressed);
  EXPECT_EQ(p->counter, 7);
  EXPECT_FALSE(estop::decode_state(l, f("188#00FF08"))->pressed);
  EXPECT_NE(estop::decode_state(l, f("188#01FF07")).error.find("complement"), std::string::npos);
  EXPECT_NE(estop::decode_state(l, f("188#02FD07")).error.find("unknown state"), std::string::npos);
  EXPECT_FALSE(estop::decode_state(l, f("188#01FE")));
  EXPECT_TRUE(same_wire_content(estop::encode_state(l, {true, 7}), f("188#01FE07")));
}

TEST(ControllerStatePdo, RoundTripAndRejects) {
  const NetworkLayout l;
  // stand, ramp running, feedback on, ramp counter 1, 3000 ms, target (20.0, -3.5) mm.
  const auto s = decode_controller_state(l, f("181#0115B80BC800DDFF"));
  ASSERT_TRUE(s) << s.error;
  EXPECT_EQ(s->state, 1);
  EXPECT_TRUE(s->ramp);
  EXPECT_FALSE(s->ramp_to_zero);
  EXPECT_TRUE(s->feedback_on);
  EXPECT_EQ(s->ramp_counter, 1);
  EXPECT_EQ(s->ramp_ms, 3000);
  EXPECT_DOUBLE_EQ(s->target_mm.x, 20.0);
  EXPECT_DOUBLE_EQ(s->target_mm.y, -3.5);
  EXPECT_TRUE(same_wire_content(encode_controller_state(l, *s), f("181#0115B80BC800DDFF")));
  EXPECT_FALSE(decode_controller_state(l, f("181#0615B80BC800DDFF")));  // state 6
  EXPECT_FALSE(decode_controller_state(l, f("181#011DB80BC800DDFF")));  // reserved bit 3
}

}  // namespace
}  // namespace stance::can
