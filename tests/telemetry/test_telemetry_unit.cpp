// Unit tests of the telemetry room's pure parts: sequence-gap counting, the
// [telemetry] config and its rules, and the conversions to the IDL types. No DDS traffic.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "config/load.hpp"
#include "telemetry/convert.hpp"
#include "telemetry/monitor_stats.hpp"
#include "telemetry/telemetry_config.hpp"
#include "telemetry/telemetry_csv.hpp"

namespace {

using namespace stance;
using namespace stance::telemetry;
namespace fs = std::filesystem;

fs::path temp_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("stance_telemetry_unit_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

fs::path write_file(const fs::path& p, const std::string& text) {
  std::ofstream(p) << text;
  return p;
}

std::string problems_of(const auto& fn) {
  try {
    fn();
  } catch (const config::ConfigError& e) {
    return e.what();
  }
  return "";
}

const config::Profile& s1() {
  static const config::Profile p = config::load_profile_by_name("S1");
  return p;
}

// --- SequenceTracker -------------------------------------------------------------------

TEST(SequenceTracker, FirstSampleIsTheBaselineAndGapsAreLost) {
  SequenceTracker t;
  t.add(41);  // joined late: 1..40 are not lost
  t.add(42);
  t.add(45);  // 43, 44 lost
  t.add(46);
  EXPECT_EQ(t.received(), 4u);
  EXPECT_EQ(t.lost(), 2u);
  EXPECT_EQ(*t.first(), 41u);
  EXPECT_EQ(*t.last(), 46u);
  EXPECT_DOUBLE_EQ(t.loss_fraction(), 2.0 / 6.0);
}

TEST(SequenceTracker, OutOfOrderAndDuplicatesAreNotLosses) {
  SequenceTracker t;
  t.add(1);
  t.add(3);
  t.add(2);  // late: counted out of order, the gap it left stays counted
  t.add(3);
  EXPECT_EQ(t.lost(), 1u);
  EXPECT_EQ(t.out_of_order(), 2u);
  EXPECT_EQ(t.to_json()["received"], 4);
}

TEST(SequenceTracker, NothingReceivedIsNoLoss) {
  SequenceTracker t;
  EXPECT_EQ(t.loss_fraction(), 0.0);
  EXPECT_TRUE(t.to_json()["first_seq"].is_null());
}


// --- Config ----------------------------------------------------------------------------

TEST(TelemetryConfig, TheShippedFileLoadsWithSafeDefaults) {
  const TelemetryConfig c =
      load_telemetry_config(fs::path(STANCE_SOURCE_DIR) / "config" / "telemetry.toml");
  EXPECT_TRUE(c.enabled);
  EXPECT_EQ(c.participant.domain_id, 0);
  EXPECT_EQ(c.participant.transport, Transport::builtin);
  EXPECT_FALSE(c.allow_remote_commands);
  EXPECT_FALSE(c.participant.security.enabled());
  EXPECT_NO_THROW(validate(c, 100.0));
}

TEST(TelemetryConfig, EveryBadValueIsNamedWithFileKeyAndRule) {
  const fs::path d = temp_dir("bad");
  const fs::path f = write_file(d / "t.toml", R"([telemetry]
domain_id = 999
transport = "tcp"
decimation = 0
jpeg_quality = 101
colour = "blue"
)");
  const std::string msg = problems_of([&] { load_telemetry_config(f); });
  EXPECT_NE(msg.find("telemetry.domain_id = 999"), std::string::npos) << msg;
  EXPECT_NE(msg.find("telemetry.transport = \"tcp\""), std::string::npos) << msg;
  EXPECT_NE(msg.find("telemetry.decimation = 0"), std::string::npos) << msg;
  EXPECT_NE(msg.find("telemetry.jpeg_quality = 101"), std::string::npos) << msg;
  EXPECT_NE(msg.find("telemetry.colour"), std::string::npos) << msg;
  EXPECT_NE(msg.find(f.string()), std::string::npos) << msg;
}

TEST(TelemetryConfig, RemoteCommandingWithoutSecurityIsRefused) {
  TelemetryConfig c;
  c.allow_remote_commands = true;
  const std::string msg = problems_of([&] { validate(c, 100.0); });
  EXPECT_NE(msg.find("telemetry.allow_remote_commands"), std::string::npos) << msg;
  EXPECT_NE(msg.find("requires DDS Security"), std::string::npos) << msg;
}

TEST(TelemetryConfig, SecurityDirectoryMustHoldEveryFile) {
  const fs::path d = temp_dir("sec");
  write_file(d / "cert.pem", "x");
  TelemetryConfig c;
  c.participant.security.directory = d;
  c.allow_remote_commands = true;
  const std::string msg = problems_of([&] { validate(c, 100.0); });
  EXPECT_NE(msg.find("key.pem: missing"), std::string::npos) << msg;
  EXPECT_NE(msg.find("governance.p7s: missing"), std::string::npos) << msg;
  EXPECT_EQ(msg.find("cert.pem: missing"), std::string::npos) << msg;
  EXPECT_EQ(msg.find("requires DDS Security"), std::string::npos) << msg;
}

TEST(TelemetryConfig, RateBelowFiftyHertzAndUdpWithoutInterfaceAreRefused) {
  TelemetryConfig c;
  c.decimation = 3;  // 100 Hz / 3 = 33 Hz
  c.participant.transport = Transport::udp;
  const std::string msg = problems_of([&] { validate(c, 100.0); });
  EXPECT_NE(msg.find("telemetry.decimation = 3"), std::string::npos) << msg;
  EXPECT_NE(msg.find("telemetry.interface"), std::string::npos) << msg;
  c.decimation = 2;
  c.participant.interface = "lo";
  EXPECT_NO_THROW(validate(c, 100.0));
}

TEST(TelemetryConfig, RelativeSecurityDirectoryIsRelativeToTheFile) {
  const fs::path d = temp_dir("rel");
  const fs::path f = write_file(d / "t.toml", "[telemetry]\n[telemetry.security]\ndirectory = \"pki/controller\"\n");
  EXPECT_EQ(load_telemetry_config(f).participant.security.directory, d / "pki/controller");
}

// --- Conversions -----------------------------------------------------------------------

app::TickRecord sample_record(const config::Profile& p) {
  app::TickRecord r;
  r.t = 1'230'000'000;
  r.tick = 123;
  r.state = states::State::lean_target;
  r.ramp = true;
  r.feedback_on = true;
  r.closed_loop = true;
  r.cop_valid = true;
  r.cop_mm = {12.5, -3.25};
  r.target_mm = {40.0, -20.0};
  r.c_ap = -0.25;
  r.c_ml = 0.5;
  r.clamped = true;
  r.fz_left_n = 310.0;
  r.fz_right_n = 290.0;
  r.walker_n = {1.0, 2.0, 55.0};
  r.pull_n = 22.0;
  r.pull_dir = PullDirection::ri;
  for (std::size_t i = 0; i < p.muscles.size(); ++i) r.applied_pw_us.push_back(static_cast<int>(10 * i));
  return r;
}

TEST(Convert, TickRecordCarriesEveryFieldInProfileOrder) {
  msg::Telemetry m;
  to_msg(sample_record(s1()), s1(), m);
  EXPECT_EQ(m.t_ns(), 1'230'000'000);
  EXPECT_EQ(m.tick(), 123u);
  EXPECT_STREQ(m.state().c_str(), "lean-target");
  EXPECT_STREQ(m.action().c_str(), "none");
  EXPECT_DOUBLE_EQ(m.cop_mm().x(), 12.5);
  EXPECT_DOUBLE_EQ(m.cop_mm().y(), -3.25);
  EXPECT_DOUBLE_EQ(m.target_mm().y(), -20.0);
  EXPECT_DOUBLE_EQ(m.c_ml(), 0.5);
  EXPECT_DOUBLE_EQ(m.walker_n().z(), 55.0);
  EXPECT_STREQ(m.pull_direction().c_str(), "RI");
  ASSERT_EQ(m.pw_us().size(), s1().muscles.size());
  ASSERT_EQ(m.amplitude_ma().size(), s1().muscles.size());
  EXPECT_EQ(m.pw_us()[3], 30);
  EXPECT_FLOAT_EQ(m.amplitude_ma()[2], static_cast<float>(s1().muscles[2].amplitude_ma));
  std::vector<std::string> flags;
  for (const auto& f : m.active_flags()) flags.push_back(f.to_string());
  EXPECT_EQ(flags, (std::vector<std::string>{"ramp", "feedback_on", "closed_loop", "clamped", "pull"}));
}

TEST(Convert, SafetyFlagsFaultActionAndInvalidCopAreActiveFlags) {
  app::TickRecord r;
  r.state = states::State::fault;
  r.action = safety::FaultAction::hold_baseline;
  r.cop_valid = false;
  r.active_flags = "plate_left_stale;walker_nan";
  std::vector<eprosima::fastrtps::fixed_string<32>> flags;
  active_flags(r, flags);
  ASSERT_EQ(flags.size(), 4u);
  EXPECT_STREQ(flags[0].c_str(), "plate_left_stale");
  EXPECT_STREQ(flags[1].c_str(), "walker_nan");
  EXPECT_STREQ(flags[2].c_str(), "cop_invalid");
  EXPECT_STREQ(flags[3].c_str(), "hold_baseline");
}

TEST(Convert, ProfileLabelsChannelsPosturesAndLimits) {
  const msg::Profile m = to_msg(s1(), 100.0);
  EXPECT_EQ(m.subject().to_string(), s1().subject.name);
  ASSERT_EQ(m.muscles().size(), s1().muscles.size());
  EXPECT_EQ(m.muscles()[0].name().to_string(), s1().muscles[0].name);
  EXPECT_EQ(m.muscles()[0].p_max_us(), s1().muscles[0].p_max_us);
  EXPECT_EQ(m.postures().size(), s1().postures.size());
  EXPECT_EQ(m.base_of_support_mm().size(), s1().base_of_support_mm.size());
  EXPECT_EQ(m.limits().hardware_pw_max_us(), s1().limits.hardware_pw_max_us);
  EXPECT_DOUBLE_EQ(m.telemetry_rate_hz(), 100.0);
}

TEST(Convert, ProfileBeyondTheIdlBoundsIsRejected) {
  config::Profile p = s1();
  while (p.muscles.size() <= kMaxChannels) p.muscles.push_back(p.muscles.front());
  EXPECT_THROW(check_profile_fits(p), std::invalid_argument);
}

TEST(Convert, StateSnapshotChangesOnReasonRampAndState) {
  states::Decision d;
  d.why = {states::ReasonCode::command_stand, "stand"};
  const StateSnapshot s = StateSnapshot::of(d, 5);
  EXPECT_TRUE(s.same_as(d));
  d.ramp = true;
  EXPECT_FALSE(s.same_as(d));
  d.ramp = false;
  d.why.text = "other";
  EXPECT_FALSE(s.same_as(d));
  msg::SupervisorState m;
  to_msg(s, s1(), m);
  EXPECT_STREQ(m.reason_name().c_str(), "command_stand");
  EXPECT_EQ(m.reason_code(), static_cast<std::uint16_t>(states::ReasonCode::command_stand));
  EXPECT_EQ(m.t_ns(), 5);
}

TEST(Convert, EventCarriesKindStatesReasonAndCommand) {
  states::Event e;
  e.kind = states::Event::Kind::refused;
  e.t = 9;
  e.from = states::State::stand;
  e.to = states::State::stand;
  e.why = {states::ReasonCode::refused_standing, "already standing"};
  e.command = "stand";
  msg::Event m;
  to_msg(e, m);
  EXPECT_STREQ(m.kind().c_str(), "refused");
  EXPECT_STREQ(m.from_state().c_str(), "stand");
  EXPECT_STREQ(m.reason_name().c_str(), "refused_standing");
  EXPECT_STREQ(m.command_text().c_str(), "stand");
}

TEST(Convert, AReusedMessageTakesAShorterStringWhole) {
  // Messages are reused between samples: "refused" written over "transition" must not leave
  // "refusedion" (Fast DDS's fixed_string::assign(ptr, n) does not NUL-terminate).
  states::Event e;
  e.kind = states::Event::Kind::transition;
  e.why.text = "a long reason text";
  msg::Event m;
  to_msg(e, m);
  e.kind = states::Event::Kind::refused;
  e.why.text = "short";
  to_msg(e, m);
  EXPECT_EQ(m.kind().to_string(), "refused");
  EXPECT_EQ(m.reason_text().to_string(), "short");
}

TEST(TelemetryCsv, HeaderNamesMusclesAndRowsHaveEqualWidth) {
  const fs::path d = temp_dir("csv");
  TelemetryCsv csv((d / "r.csv").string());
  csv.set_profile(to_msg(s1(), 100.0));
  msg::Telemetry m;
  to_msg(sample_record(s1()), s1(), m);
  m.seq(1);
  csv.write(m);
  m.seq(2);
  csv.write(m);
  csv.close();
  std::ifstream in(d / "r.csv");
  std::string header, row1, row2;
  std::getline(in, header);
  std::getline(in, row1);
  std::getline(in, row2);
  EXPECT_NE(header.find("pw_" + s1().muscles[0].name + "_us"), std::string::npos) << header;
  const auto commas = [](const std::string& s) { return std::count(s.begin(), s.end(), ','); };
  EXPECT_EQ(commas(header), commas(row1));
  EXPECT_EQ(commas(row1), commas(row2));
  EXPECT_EQ(row2.rfind("2,", 0), 0u);
  EXPECT_NE(row1.find("ramp|feedback_on|closed_loop|clamped|pull"), std::string::npos) << row1;
}

}  // namespace
