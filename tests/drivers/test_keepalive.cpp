// The stimulator's keep-alive as a pure function of time (sim/can_devices/stim_keepalive.hpp).
#include <gtest/gtest.h>

#include "sim/can_devices/stim_keepalive.hpp"

namespace stance::sim::can_devices {
namespace {

using can::stim::StimMode;

KeepAliveTimes times() { return {from_ms(300), from_ms(100), from_seconds(5.0), from_seconds(3.0)}; }

TEST(KeepAlive, NotArmedUntilTheFirstCommand) {
  StimKeepAlive k(times());
  EXPECT_EQ(k.mode(), StimMode::idle);
  k.start(0);
  EXPECT_EQ(k.update(from_seconds(10)), StimMode::normal) << "nothing to hold before a command";
}

TEST(KeepAlive, MissingCommandsTripHoldThenRampThenOff) {
  StimKeepAlive k(times());
  Nanos t = 0;
  k.start(t);
  for (; t <= from_seconds(1); t += from_ms(10)) {
    k.on_controller_heartbeat(t);
    ASSERT_TRUE(k.on_command(t));
    ASSERT_EQ(k.update(t), StimMode::normal);
  }
  const Nanos last = t - from_ms(10);
  EXPECT_EQ(k.update(last + from_ms(100)), StimMode::normal);
  EXPECT_EQ(k.update(last + from_ms(101)), StimMode::keepalive_hold);
  EXPECT_NE(k.trip_reason().find("no command for 101 ms"), std::string::npos) << k.trip_reason();
  const Nanos trip = k.tripped_at();
  EXPECT_DOUBLE_EQ(k.hold_fraction(trip + from_seconds(4.9)), 1.0);
  EXPECT_EQ(k.update(trip + from_seconds(5.0)), StimMode::keepalive_ramp);
  EXPECT_NEAR(k.hold_fraction(trip + from_seconds(6.5)), 0.5, 1e-9);
  EXPECT_EQ(k.update(trip + from_seconds(8.0)), StimMode::keepalive_off);
  EXPECT_DOUBLE_EQ(k.hold_fraction(trip + from_seconds(8.0)), 0.0);
  EXPECT_FALSE(k.on_command(trip + from_seconds(9))) << "latched until NMT start";
  k.start(trip + from_seconds(10));
  EXPECT_TRUE(k.on_command(trip + from_seconds(10)));
  EXPECT_EQ(k.update(trip + from_seconds(10)), StimMode::normal);
}

TEST(KeepAlive, MissingHeartbeatTripsEvenWithCommands) {
  StimKeepAlive k(times());
  k.start(0);
  k.on_controller_heartbeat(0);
  Nanos t = 0;
  for (; t <= from_ms(300); t += from_ms(10)) {
    k.on_command(t);
    ASSERT_EQ(k.update(t), StimMode::normal);
  }
  k.on_command(t);
  EXPECT_EQ(k.update(t), StimMode::keepalive_hold);
  EXPECT_NE(k.trip_reason().find("controller heartbeat missing"), std::string::npos);
}

}  // namespace
}  // namespace stance::sim::can_devices
