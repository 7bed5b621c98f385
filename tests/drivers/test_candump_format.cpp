// The can-utils text forms: what cansend takes and candump -L prints.
#include <gtest/gtest.h>

#include <linux/can.h>
#include <linux/can/error.h>

#include "drivers/socketcan/bus_state.hpp"
#include "drivers/socketcan/candump_format.hpp"

namespace stance::can {
namespace {

TEST(CompactFrame, ClassicStandard) {
  const auto p = parse_compact_frame("605#2F.60.60.00.04.00.00.00");
  ASSERT_TRUE(p.frame) << p.error;
  EXPECT_EQ(p.frame->id, 0x605u);
  EXPECT_FALSE(p.frame->extended);
  EXPECT_EQ(p.frame->len, 8);
  EXPECT_EQ(p.frame->data[0], 0x2F);
  EXPECT_EQ(p.frame->data[4], 0x04);
  EXPECT_EQ(to_compact(*p.frame), "605#2F60600004000000");
  EXPECT_EQ(parse_compact_frame("080#").frame->len, 0);
}

TEST(CompactFrame, ExtendedRemoteFdAndErrorFrames) {
  const CanFrame e = frame_from_compact("1F334455#1122");
  EXPECT_TRUE(e.extended);
  EXPECT_EQ(e.id, 0x1F334455u);
  EXPECT_EQ(to_compact(e), "1F334455#1122");
  const CanFrame r = frame_from_compact("123#R4");
  EXPECT_TRUE(r.remote);
  EXPECT_EQ(r.len, 4);
  EXPECT_EQ(to_compact(r), "123#R4");
  const CanFrame fd = frame_from_compact("123##1" "00112233445566778899AABB");
  EXPECT_TRUE(fd.fd);
  EXPECT_TRUE(fd.brs);
  EXPECT_FALSE(fd.esi);
  EXPECT_EQ(fd.len, 12);
  EXPECT_EQ(to_compact(fd), "123##100112233445566778899AABB");
  // Bus-off as SocketCAN reports it: CAN_ERR_FLAG | CAN_ERR_BUSOFF.
  const CanFrame err = frame_from_compact("20000040#0000000000000000");
  EXPECT_TRUE(err.error);
  EXPECT_EQ(err.id, static_cast<std::uint32_t>(CAN_ERR_BUSOFF));
  EXPECT_EQ(to_compact(err), "20000040#0000000000000000");
  EXPECT_NE(describe_error_frame(err).find("bus-off"), std::string::npos);
}

TEST(CompactFrame, RejectsWithReason) {
  EXPECT_NE(parse_compact_frame("605").error.find("no '#'"), std::string::npos);
  EXPECT_NE(parse_compact_frame("6051#00").error.find("3 (standard) or 8"), std::string::npos);
  EXPECT_NE(parse_compact_frame("800#00").error.find("over 7FF"), std::string::npos);
  EXPECT_NE(parse_compact_frame("60G#00").error.find("not hexadecimal"), std::string::npos);
  EXPECT_NE(parse_compact_frame("605#0").error.find("odd number"), std::string::npos);
  EXPECT_NE(parse_compact_frame("605#001122334455667788").error.find("more than 8"),
            std::string::npos);
  EXPECT_NE(parse_compact_frame("123##1" "001122334455667788").error.find("valid FD length"),
            std::string::npos);  // 9 bytes
  EXPECT_NE(parse_compact_frame("123##8").error.find("flags"), std::string::npos);
  EXPECT_NE(parse_compact_frame("20000040#00").error.find("8 data bytes"), std::string::npos);
  EXPECT_NE(parse_compact_frame("123#R9").error.find("0-8"), std::string::npos);
  EXPECT_NE(parse_compact_frame("123#1122334455667788_9").error.find("len8_dlc"),
            std::string::npos);
  EXPECT_THROW(frame_from_compact("xyz"), std::invalid_argument);
}

TEST(CandumpLog, ParsesTimestampInterfaceAndFrame) {
  const CandumpLine l = parse_candump_line("(1700000000.123456) vcan0 705#05\n");
  ASSERT_TRUE(l.frame) << l.error;
  EXPECT_EQ(l.interface, "vcan0");
  EXPECT_EQ(l.frame->id, 0x705u);
  EXPECT_EQ(l.frame->timestamp, 1700000000LL * 1'000'000'000 + 123'456'000);
  EXPECT_FALSE(parse_candump_line("").frame);
  EXPECT_TRUE(parse_candump_line("").error.empty());
  EXPECT_TRUE(parse_candump_line("# comment").error.empty());
  EXPECT_NE(parse_candump_line("705#05").error.find("must start"), std::string::npos);
  EXPECT_NE(parse_candump_line("(17.12) vcan0 705#05").error.find("6 digits"), std::string::npos);
  EXPECT_NE(parse_candump_line("(1700000000.123456) vcan0").error.find("no frame"),
            std::string::npos);
  EXPECT_NE(parse_candump_line("(1700000000.123456) vcan0 705#0").error.find("odd"),
            std::string::npos);
  // candump -x appends the direction.
  EXPECT_TRUE(parse_candump_line("(1700000000.000001) vcan0 705#05 R").frame);
}

TEST(FrameShape, ProblemsAreNamed) {
  CanFrame f = frame_from_compact("123#00");
  EXPECT_TRUE(frame_problem(f).empty());
  f.len = 9;
  EXPECT_NE(frame_problem(f).find("longer than 8"), std::string::npos);
  f.fd = true;
  EXPECT_NE(frame_problem(f).find("not allowed"), std::string::npos);
  f.len = 12;
  EXPECT_TRUE(frame_problem(f).empty());
  f.id = 0x800;
  EXPECT_NE(frame_problem(f).find("identifier"), std::string::npos);
  EXPECT_THROW(classic_frame(0x800, {}), std::invalid_argument);
}

}  // namespace
}  // namespace stance::can
