// The in-process bus, the bus-state tracker, and SocketCanBus's refusal on a kernel without
// CAN (the real socket is exercised in the VM: test_socketcan_vcan).
#include <gtest/gtest.h>

#include <linux/can.h>
#include <linux/can/error.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>

#include "drivers/socketcan/candump_format.hpp"
#include "drivers/socketcan/in_process_bus.hpp"
#include "drivers/socketcan/socketcan_bus.hpp"

namespace stance::can {
namespace {

CanFrame f(const char* text) { return frame_from_compact(text); }

CanFrame crtl_error(std::uint8_t crtl) {
  CanFrame e = f("20000004#0000000000000000");
  e.data[1] = crtl;
  return e;
}

TEST(InProcessBus, DeliversToOthersWithTimestampNotToSender) {
  ManualClock clock;
  InProcessNetwork net(clock.function());
  auto a = net.open("a");
  auto b = net.open("b");
  auto c = net.open("c");
  clock.set(from_ms(5));
  ASSERT_TRUE(a->send(f("705#05")));
  EXPECT_FALSE(a->receive()) << "no echo to the sender";
  for (InProcessBus* rx : {b.get(), c.get()}) {
    const auto got = rx->receive();
    ASSERT_TRUE(got);
    EXPECT_TRUE(same_wire_content(*got, f("705#05")));
    EXPECT_EQ(got->timestamp, from_ms(5));
    EXPECT_FALSE(rx->receive()) << "non-blocking: nothing more";
  }
  EXPECT_EQ(a->counters().tx_frames, 1u);
  EXPECT_EQ(b->counters().rx_frames, 1u);
}

TEST(InProcessBus, FiltersAndOverflow) {
  ManualClock clock;
  InProcessNetwork net(clock.function());
  auto tx = net.open("tx");
  auto rx = net.open("rx", 2);
  ASSERT_TRUE(rx->set_filters({{0x700, 0x780, false}}));  // heartbeats only
  tx->send(f("605#4041600000000000"));
  tx->send(f("705#05"));
  tx->send(f("706#05"));
  tx->send(f("707#05"));  // queue of 2 is full
  EXPECT_EQ(rx->pending(), 2u);
  EXPECT_EQ(rx->rx_dropped(), 1u);
  EXPECT_EQ(rx->receive()->id, 0x705u);
  // Error frames pass any filter.
  net.inject_error_frame(crtl_error(CAN_ERR_CRTL_TX_PASSIVE));
  rx->receive();
  EXPECT_TRUE(rx->receive()->error);
}

TEST(InProcessBus, RefusesMalformedAndFdOnClassicBus) {
  ManualClock clock;
  InProcessNetwork classic(clock.function(), false);
  auto a = classic.open("a");
  CanFrame bad = f("123#00");
  bad.len = 9;
  EXPECT_FALSE(a->send(bad));
  const IoStatus fd = a->send(f("123##000112233"));
  EXPECT_FALSE(fd);
  EXPECT_NE(fd.error.find("classic bus"), std::string::npos);
  a->fail_sends("transceiver unplugged");
  const IoStatus dead = a->send(f("123#00"));
  EXPECT_NE(dead.error.find("transceiver unplugged"), std::string::npos);
  EXPECT_EQ(a->counters().tx_refused, 3u);
}

TEST(InProcessBus, IdleHookRunsWhenWaitingOnAnEmptyQueue) {
  ManualClock clock;
  InProcessNetwork net(clock.function());
  auto a = net.open("a");
  auto b = net.open("b");
  int calls = 0;
  net.set_idle_hook([&](Nanos timeout) {
    ++calls;
    clock.advance(timeout);
    b->send(f("705#05"));
  });
  EXPECT_TRUE(a->wait_readable(from_ms(2)));
  EXPECT_EQ(calls, 1);
  EXPECT_EQ(clock.now(), from_ms(2));
  EXPECT_TRUE(a->wait_readable(from_ms(2))) << "a frame is already queued: no hook";
  EXPECT_EQ(calls, 1);
}

TEST(BusState, ErrorPassiveBusOffAndRecoveryFromErrorFrames) {
  ManualClock clock;
  InProcessNetwork net(clock.function());
  auto a = net.open("a");
  auto b = net.open("b");
  EXPECT_EQ(a->state(), BusState::ok);
  net.inject_error_frame(crtl_error(CAN_ERR_CRTL_RX_WARNING));
  a->receive();
  EXPECT_EQ(a->state(), BusState::ok);
  EXPECT_EQ(a->tracker().warnings(), 1u);
  net.inject_error_frame(crtl_error(CAN_ERR_CRTL_TX_PASSIVE));
  a->receive();
  EXPECT_EQ(a->state(), BusState::error_passive);
  net.inject_error_frame(f("20000040#0000000000000000"));  // CAN_ERR_BUSOFF
  a->receive();
  EXPECT_EQ(a->state(), BusState::bus_off);
  EXPECT_EQ(a->tracker().last_change(), "error-passive -> bus-off (CAN_ERR_BUSOFF)");
  const IoStatus s = a->send(f("705#05"));
  EXPECT_FALSE(s) << "a bus-off controller does not transmit";
  EXPECT_NE(s.error.find("bus-off"), std::string::npos);
  while (const auto got = b->receive()) EXPECT_TRUE(got->error) << "nothing sent while bus-off";
  // Passive after bus-off does not leave bus-off; a restart does.
  net.inject_error_frame(crtl_error(CAN_ERR_CRTL_RX_PASSIVE));
  a->receive();
  EXPECT_EQ(a->state(), BusState::bus_off);
  net.inject_error_frame(f("20000100#0000000000000000"));  // CAN_ERR_RESTARTED
  a->receive();
  EXPECT_EQ(a->state(), BusState::ok);
  EXPECT_TRUE(a->send(f("705#05")));
  EXPECT_EQ(a->tracker().bus_off_events(), 1u);
}

TEST(SocketCanBus, FailsWithAClearErrorWithoutCan) {
  const int probe = ::socket(PF_CAN, SOCK_RAW, CAN_RAW);
  const int probe_errno = errno;
  if (probe >= 0) ::close(probe);
  std::string error;
  auto bus = SocketCanBus::open("stancenone0", {}, error);
  EXPECT_EQ(bus, nullptr);
  if (probe < 0 && probe_errno == EAFNOSUPPORT) {
    EXPECT_NE(error.find("errno 97"), std::string::npos) << error;
    EXPECT_NE(error.find("no SocketCAN"), std::string::npos) << error;
  } else {
    EXPECT_NE(error.find("no such CAN interface"), std::string::npos) << error;
  }
  EXPECT_EQ(SocketCanBus::open("", {}, error), nullptr);
  EXPECT_NE(error.find("interface name"), std::string::npos);
  EXPECT_EQ(SocketCanBus::open("a-name-far-too-long-for-ifnamsiz", {}, error), nullptr);
}

// Hardware runs at time scale 1; a slower bus clock only on a virtual interface (vcan, vxcan:
// under /sys/devices/virtual/net), where an emulated rig runs every node at the same scale.
TEST(SocketCanBus, TimeScaleBelowOneOnlyOnAVirtualInterface) {
  EXPECT_EQ(time_scale_problem("stancenone0", 1.0), "");
  EXPECT_NE(time_scale_problem("lo", 0.0).find("outside (0, 1]"), std::string::npos);
  EXPECT_NE(time_scale_problem("lo", 1.5).find("outside (0, 1]"), std::string::npos);
  const std::string missing = time_scale_problem("stancenone0", 0.25);
  EXPECT_NE(missing.find("only for an emulated test rig on a virtual CAN interface"), std::string::npos)
      << missing;
  EXPECT_NE(missing.find("stancenone0"), std::string::npos) << missing;
  // The loopback device is a virtual network device on every Linux machine.
  EXPECT_EQ(time_scale_problem("lo", 0.25), "");
}

}  // namespace
}  // namespace stance::can
