// CiA 301 codecs against byte vectors written as CiA 301 / 402 print them (node 5), not as our
// encoder produces them: each test parses the candump text, decodes it, and only then checks
// that our encoder gives the same bytes back.
#include <gtest/gtest.h>

#include "drivers/socketcan/canopen.hpp"
#include "drivers/socketcan/canopen_emcy.hpp"
#include "drivers/socketcan/canopen_sdo.hpp"
#include "drivers/socketcan/candump_format.hpp"
#include "drivers/socketcan/heartbeat_monitor.hpp"
#include "drivers/socketcan/sdo_client.hpp"

namespace stance::can::canopen {
namespace {

CanFrame f(const char* text) { return frame_from_compact(text); }

TEST(Nmt, StartNode5FromCiaVector) {
  const auto m = decode_nmt(f("000#0105"));
  ASSERT_TRUE(m) << m.error;
  EXPECT_EQ(m->command, NmtCommand::start);
  EXPECT_EQ(m->node, 5);
  EXPECT_TRUE(same_wire_content(encode_nmt(NmtCommand::start, 5), f("000#0105")));
}

TEST(Nmt, EveryCommandSpecifier) {
  EXPECT_EQ(decode_nmt(f("000#0205"))->command, NmtCommand::stop);
  EXPECT_EQ(decode_nmt(f("000#8005"))->command, NmtCommand::enter_pre_operational);
  EXPECT_EQ(decode_nmt(f("000#8105"))->command, NmtCommand::reset_node);
  EXPECT_EQ(decode_nmt(f("000#8205"))->command, NmtCommand::reset_communication);
  const auto all = decode_nmt(f("000#0100"));
  ASSERT_TRUE(all);
  EXPECT_TRUE(all->addresses(5));
  EXPECT_TRUE(all->addresses(100));
  EXPECT_FALSE(decode_nmt(f("000#0105"))->addresses(6));
}

TEST(Nmt, MalformedIsRejectedWithReason) {
  EXPECT_NE(decode_nmt(f("000#01")).error.find("length 1"), std::string::npos);
  EXPECT_NE(decode_nmt(f("000#010500")).error.find("length 3"), std::string::npos);
  EXPECT_NE(decode_nmt(f("000#0305")).error.find("unknown command"), std::string::npos);
  EXPECT_NE(decode_nmt(f("000#0180")).error.find("over 127"), std::string::npos);
  EXPECT_FALSE(decode_nmt(f("000#R")));
  EXPECT_FALSE(decode_nmt(f("00000000#0105")));  // extended id 0 is not NMT
}

TEST(Heartbeat, OperationalNode5FromCiaVector) {
  const auto h = decode_heartbeat(f("705#05"));
  ASSERT_TRUE(h) << h.error;
  EXPECT_EQ(h->node, 5);
  EXPECT_EQ(h->state, NmtState::operational);
  EXPECT_TRUE(same_wire_content(encode_heartbeat(5, NmtState::operational), f("705#05")));
  EXPECT_EQ(decode_heartbeat(f("705#00"))->state, NmtState::boot_up);
  EXPECT_EQ(decode_heartbeat(f("705#04"))->state, NmtState::stopped);
  EXPECT_EQ(decode_heartbeat(f("705#7F"))->state, NmtState::pre_operational);
}

TEST(Heartbeat, MalformedIsRejected) {
  EXPECT_FALSE(decode_heartbeat(f("705#")));
  EXPECT_FALSE(decode_heartbeat(f("705#0500")));
  EXPECT_NE(decode_heartbeat(f("705#85")).error.find("toggle"), std::string::npos);
  EXPECT_NE(decode_heartbeat(f("705#06")).error.find("unknown NMT state"), std::string::npos);
  EXPECT_FALSE(decode_heartbeat(f("700#05")));  // node 0 does not exist
  EXPECT_FALSE(decode_heartbeat(f("780#05")));
}

TEST(Sync, WithAndWithoutCounter) {
  EXPECT_FALSE(decode_sync(f("080#"))->counter.has_value());
  EXPECT_EQ(*decode_sync(f("080#F0"))->counter, 240);
  EXPECT_FALSE(decode_sync(f("080#00")));
  EXPECT_FALSE(decode_sync(f("080#F1")));
  EXPECT_FALSE(decode_sync(f("080#0101")));
  EXPECT_EQ(next_sync_counter(240), 1);
  EXPECT_EQ(next_sync_counter(7), 8);
}

TEST(Sdo, WriteModesOfOperationTo4FromCiaVector) {
  // CiA 402: 0x6060:00 = 4 (profile torque) is a 1-byte expedited download, cs 0x2F.
  const auto r = decode_sdo_request(f("605#2F60600004000000"), 5);
  ASSERT_TRUE(r) << r.error;
  EXPECT_EQ(r->kind, SdoRequest::Kind::download);
  EXPECT_EQ(r->address.index, 0x6060);
  EXPECT_EQ(r->address.sub, 0);
  EXPECT_EQ(r->size, 1);
  EXPECT_EQ(r->value, 4u);
  EXPECT_TRUE(same_wire_content(encode_sdo_download(5, {0x6060, 0}, 4, 1),
                                f("605#2F60600004000000")));
}

TEST(Sdo, ConfirmationOfThatWriteFromCiaVector) {
  const auto r = decode_sdo_response(f("585#6060600000000000"), 5);
  ASSERT_TRUE(r) << r.error;
  EXPECT_EQ(r->kind, SdoResponse::Kind::download_done);
  EXPECT_EQ(r->address.index, 0x6060);
  EXPECT_TRUE(same_wire_content(encode_sdo_download_done(5, {0x6060, 0}),
                                f("585#6060600000000000")));
}

TEST(Sdo, ControlwordEnableOperationFromCiaVector) {
  const auto r = decode_sdo_request(f("605#2B4060000F000000"), 5);
  ASSERT_TRUE(r) << r.error;
  EXPECT_EQ(r->address.index, 0x6040);
  EXPECT_EQ(r->size, 2);
  EXPECT_EQ(r->value, 0x000Fu);
  EXPECT_TRUE(same_wire_content(encode_sdo_download(5, {0x6040, 0}, 0x0F, 2),
                                f("605#2B4060000F000000")));
}

TEST(Sdo, AbortObjectDoesNotExistFromCiaVector) {
  // Abort code 0x06020000 little-endian in bytes 4-7.
  const auto r = decode_sdo_response(f("585#8000200000000206"), 5);
  ASSERT_TRUE(r) << r.error;
  EXPECT_EQ(r->kind, SdoResponse::Kind::abort);
  EXPECT_EQ(r->address.index, 0x2000);
  EXPECT_EQ(r->value, 0x06020000u);
  EXPECT_EQ(sdo_abort_text(r->value), "object does not exist in the object dictionary");
  EXPECT_TRUE(same_wire_content(encode_sdo_abort(5, {0x2000, 0}, 0x06020000, false),
                                f("585#8000200000000206")));
}

TEST(Sdo, UploadRequestAndExpeditedResponses) {
  const auto q = decode_sdo_request(f("605#4041600000000000"), 5);  // read statusword
  ASSERT_TRUE(q);
  EXPECT_EQ(q->kind, SdoRequest::Kind::upload);
  EXPECT_EQ(q->address.index, 0x6041);
  const auto a = decode_sdo_response(f("585#4B41600037020000"), 5);
  ASSERT_TRUE(a) << a.error;
  EXPECT_EQ(a->kind, SdoResponse::Kind::upload_data);
  EXPECT_EQ(a->size, 2);
  EXPECT_EQ(a->value, 0x0237u);
  EXPECT_EQ(decode_sdo_response(f("585#4376600020A10700"), 5)->value, 500000u);  // 4 bytes
  EXPECT_EQ(decode_sdo_response(f("585#4F61600004000000"), 5)->value, 4u);        // 1 byte
  EXPECT_EQ(sdo_signed(0xFFFF, 2), -1);
  EXPECT_EQ(sdo_signed(0x7F, 1), 127);
  EXPECT_EQ(sdo_signed(0x80, 1), -128);
}

TEST(Sdo, MalformedIsRejectedWithReason) {
  EXPECT_NE(decode_sdo_request(f("605#2F606000040000"), 5).error.find("length 7"),
            std::string::npos);
  EXPECT_NE(decode_sdo_request(f("605#2160600004000000"), 5).error.find("segmented"),
            std::string::npos);
  EXPECT_NE(decode_sdo_request(f("605#2F60600004010000"), 5).error.find("beyond the 1 bytes"),
            std::string::npos);
  EXPECT_NE(decode_sdo_request(f("605#A060600000000000"), 5).error.find("command specifier"),
            std::string::npos);  // block upload
  EXPECT_NE(decode_sdo_response(f("585#4160600008000000"), 5).error.find("segmented"),
            std::string::npos);
  EXPECT_FALSE(decode_sdo_response(f("585#6060600001000000"), 5));  // confirmation with data
  EXPECT_FALSE(decode_sdo_response(f("586#6060600000000000"), 5));  // another node's
  EXPECT_FALSE(decode_sdo_request(f("585#2F60600004000000"), 5));   // wrong direction
}

TEST(SdoClient, OneInFlightThenOutcomes) {
  SdoClient c(5, from_ms(100));
  c.enqueue({true, {0x6060, 0}, 4, 1, "set profile torque mode"});
  c.enqueue({false, {0x6061, 0}, 0, 0, "read mode display"});
  const auto first = c.next_frame(0);
  ASSERT_TRUE(first);
  EXPECT_TRUE(same_wire_content(*first, f("605#2F60600004000000")));
  EXPECT_FALSE(c.next_frame(0)) << "second request must wait for the first response";
  std::string err;
  const auto done = c.on_response(f("585#6060600000000000"), err);
  ASSERT_TRUE(done) << err;
  EXPECT_TRUE(done->ok);
  const auto second = c.next_frame(from_ms(1));
  ASSERT_TRUE(second);
  EXPECT_TRUE(same_wire_content(*second, f("605#4061600000000000")));
  const auto aborted = c.on_response(f("585#8061600000000206"), err);
  ASSERT_TRUE(aborted);
  EXPECT_FALSE(aborted->ok);
  EXPECT_EQ(aborted->abort_code, 0x06020000u);
  EXPECT_NE(aborted->error.find("object does not exist"), std::string::npos);
  EXPECT_TRUE(c.idle());
}

TEST(SdoClient, TimeoutAndStrayResponses) {
  SdoClient c(5, from_ms(100));
  std::string err;
  EXPECT_FALSE(c.on_response(f("585#6060600000000000"), err));
  EXPECT_NE(err.find("no request"), std::string::npos);
  c.enqueue({true, {0x6071, 0}, 200, 2, "set target torque"});
  ASSERT_TRUE(c.next_frame(0));
  EXPECT_FALSE(c.check_timeout(from_ms(100)));
  const auto t = c.check_timeout(from_ms(101));
  ASSERT_TRUE(t);
  EXPECT_EQ(t->abort_code, sdo_abort::timeout);
  EXPECT_NE(t->error.find("no response"), std::string::npos);
  // A confirmation for another object fails the transfer in flight.
  c.enqueue({true, {0x6071, 0}, 200, 2, "set target torque"});
  ASSERT_TRUE(c.next_frame(from_ms(200)));
  const auto wrong = c.on_response(f("585#6060600000000000"), err);
  ASSERT_TRUE(wrong);
  EXPECT_FALSE(wrong->ok);
  EXPECT_NE(wrong->error.find("names"), std::string::npos);
}

TEST(Emcy, DecodesAndRejects) {
  // Copley-style over-current on node 5: code 0x2310, register current|generic.
  const auto e = decode_emcy(f("085#1023030000000000"));
  ASSERT_TRUE(e) << e.error;
  EXPECT_EQ(e->node, 5);
  EXPECT_EQ(e->code, 0x2310);
  EXPECT_EQ(e->error_register, 0x03);
  EXPECT_FALSE(e->is_reset());
  EXPECT_EQ(describe_emcy_code(0x2310), "continuous over-current, device output side");
  EXPECT_EQ(describe_emcy_code(0x2399), "current");
  EXPECT_TRUE(decode_emcy(f("085#0000000000000000"))->is_reset());
  EXPECT_FALSE(decode_emcy(f("085#102303")));
  EXPECT_FALSE(decode_emcy(f("080#1023030000000000")));  // that is SYNC's id
  Emergency out;
  out.node = 5;
  out.code = 0x2310;
  out.error_register = 0x03;
  EXPECT_TRUE(same_wire_content(encode_emcy(out), f("085#1023030000000000")));
}

TEST(HeartbeatMonitor, TimeoutIsAPureFunctionOfTime) {
  HeartbeatConsumer c(5, from_ms(300));
  EXPECT_FALSE(c.lost(from_seconds(10))) << "not monitored until armed or seen";
  c.arm(0);
  EXPECT_FALSE(c.lost(from_ms(300)));
  EXPECT_TRUE(c.lost(from_ms(301))) << "a node that never speaks is lost one timeout later";
  c.on_heartbeat(from_ms(400), NmtState::operational);
  EXPECT_FALSE(c.lost(from_ms(700)));
  EXPECT_TRUE(c.lost(from_ms(701)));
  EXPECT_EQ(c.silence(from_ms(701)), from_ms(301));
  HeartbeatProducer p(from_ms(100));
  EXPECT_TRUE(p.due(0));
  p.sent(0);
  EXPECT_FALSE(p.due(from_ms(99)));
  EXPECT_TRUE(p.due(from_ms(100)));
  p.announce();
  EXPECT_TRUE(p.due(from_ms(1)));
}

}  // namespace
}  // namespace stance::can::canopen
