// Worst-case bus load of the protocol (docs/can_protocol.md, "Bus load").
#include <gtest/gtest.h>

#include <cstdio>

#include "config/load.hpp"
#include "drivers/socketcan/bus_load.hpp"

namespace stance::can {
namespace {

TEST(BusLoad, WorstCaseFrameBitsIncludeStuffing) {
  // Davis et al. 2007: 11-bit id, 8 bytes: 135 bits; 0 bytes: 55; 29-bit id, 8 bytes: 160.
  EXPECT_EQ(classic_frame_bits_worst_case(8), 135);
  EXPECT_EQ(classic_frame_bits_worst_case(0), 55);
  EXPECT_EQ(classic_frame_bits_worst_case(1), 65);
  EXPECT_EQ(classic_frame_bits_worst_case(4), 95);
  EXPECT_EQ(classic_frame_bits_worst_case(8, true), 160);
}

TEST(BusLoad, ShippedProfilesAtTheirRateStayUnderHalfTheBus) {
  for (const char* name : {"S1", "S2"}) {
    const config::Profile p = config::load_profile_by_name(name);
    const NetworkLayout l = layout_for(p);
    const BusLoad load = protocol_bus_load(l, p.control.rate_hz);
    std::printf("%s, %d channels, %.0f Hz:\n%s", name, l.stim_channels, p.control.rate_hz,
                format_bus_load(load).c_str());
    EXPECT_LT(load.fraction(kBitrate), kMaxLoadFraction) << name;
    EXPECT_TRUE(bus_load_problem(l, p.control.rate_hz).empty());
  }
}

TEST(BusLoad, FasterRatesAreRefusedWithTheReason) {
  const config::Profile p = config::load_profile_by_name("S1");
  const NetworkLayout l = layout_for(p);
  EXPECT_GT(protocol_bus_load(l, 125.0).fraction(kBitrate), kMaxLoadFraction);
  const std::string why = bus_load_problem(l, 125.0);
  EXPECT_NE(why.find("over the 50 % limit"), std::string::npos) << why;
  EXPECT_NE(why.find("22 stimulator channels"), std::string::npos) << why;
  // Load scales with the channels: 3 channels per frame.
  NetworkLayout small = l;
  small.stim_channels = 6;
  EXPECT_LT(protocol_bus_load(small, 100.0).bits_per_s, protocol_bus_load(l, 100.0).bits_per_s);
}

}  // namespace
}  // namespace stance::can
