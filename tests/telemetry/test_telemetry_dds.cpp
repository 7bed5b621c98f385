// DDS integration tests (label dds). ctest runs each one under scripts/netns-run, so all the
// processes of a test share a fresh network namespace with only loopback and nothing else on
// the machine can be discovered or disturb them. Loss percentages are asserted; speed never.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <thread>

#include "config/load.hpp"
#include "tests/telemetry/process.hpp"

namespace {

using namespace std::chrono_literals;
using stance::test::Process;
using nlohmann::json;
namespace fs = std::filesystem;

fs::path work_dir(const std::string& name) {
  const fs::path d = fs::path(STANCE_BINARY_DIR) / "tests" / "telemetry" / "work" / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// The JSON after "<tag> " on its line of `out`.
json tagged_json(const std::string& out, const std::string& tag) {
  const std::string key = tag + " ";
  std::istringstream lines(out);
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind(key, 0) == 0) return json::parse(line.substr(key.size()));
  }
  ADD_FAILURE() << "no '" << tag << "' line in:\n" << out;
  return json::object();
}

std::size_t s1_muscles() { return stance::config::load_profile_by_name("S1").muscles.size(); }

std::vector<std::string> monitor_args(double duration_s, const std::string& security = "") {
  std::vector<std::string> a{STANCE_MONITOR, "--duration", std::to_string(duration_s), "--quiet"};
  if (!security.empty()) {
    a.push_back("--security");
    a.push_back(security);
  }
  return a;
}

fs::path make_pki(const fs::path& dir) {
  const fs::path pki = dir / "pki";
  const std::string cmd = std::string(STANCE_SOURCE_DIR) + "/scripts/security/make-lab-pki '" +
                          pki.string() + "' > '" + (dir / "pki.log").string() + "' 2>&1";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
  return pki;
}

fs::path write_file(const fs::path& p, const std::string& text) {
  std::ofstream(p) << text;
  return p;
}

// Rows of a monitor recording: seq -> t_ns.
std::map<std::uint64_t, long long> recorded_times(const fs::path& csv) {
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);  // header
  std::map<std::uint64_t, long long> rows;
  while (std::getline(in, line)) {
    std::istringstream f(line);
    std::string seq, dropped, t;
    std::getline(f, seq, ',');
    std::getline(f, dropped, ',');
    std::getline(f, t, ',');
    rows[std::stoull(seq)] = std::stoll(t);
  }
  return rows;
}

// A monitor in another process receives the telemetry of a paced loop at `rate_hz` for 10 s
// of loop time: the publisher starts its loop once the monitor has matched, and the monitor is
// stopped (SIGTERM, as an operator's Ctrl-C) once the publisher has finished, so it can be
// compared sample for sample with what was published.
void run_rate_test(double rate_hz, const std::string& name) {
  const fs::path dir = work_dir(name);
  std::vector<std::string> m = monitor_args(300.0);
  m.push_back("--record");
  m.push_back((dir / "recording.csv").string());
  Process monitor(m, dir / "monitor");
  Process publisher({STANCE_TEST_PUBLISHER, "--rate-hz", std::to_string(rate_hz), "--duration",
                     "10", "--wait-readers", "1"},
                    dir / "publisher");
  ASSERT_EQ(publisher.wait_or_kill(120s), 0) << publisher.err();
  std::this_thread::sleep_for(1s);  // the last samples in flight
  monitor.signal(SIGTERM);
  ASSERT_EQ(monitor.wait_or_kill(60s), 0) << monitor.err();
  json s = tagged_json(monitor.out(), "SUMMARY");
  json p = tagged_json(publisher.out(), "PUBLISHER");
  json& t = s["telemetry"];
  std::printf("%.0f Hz: monitor %s\n         publisher %s\n", rate_hz, s.dump().c_str(),
              p.dump().c_str());
  ::testing::Test::RecordProperty("telemetry_received", t["received"].get<int>());
  ::testing::Test::RecordProperty("telemetry_lost", t["lost"].get<int>());

  // Best effort on loopback: under 1 % lost, counted both as sequence gaps at the monitor
  // and against what the publisher wrote. Reliable state and events: none lost.
  // Queue drops (the publisher thread fell behind the loop) count as lost too.
  const auto offered = p["offered"].get<std::uint64_t>();
  const auto received = t["received"].get<std::uint64_t>();
  EXPECT_EQ(offered, static_cast<std::uint64_t>(std::llround(10.0 * rate_hz)) + 1);  // t = 0..10 s
  EXPECT_LE(received, p["published"].get<std::uint64_t>());
  EXPECT_LT(100.0 * static_cast<double>(offered - received) / static_cast<double>(offered), 1.0);
  EXPECT_LT(t["loss_pct"].get<double>(), 1.0);
  EXPECT_TRUE(s["interrupted"].get<bool>());
  EXPECT_EQ(s["state"]["lost"], 0);
  EXPECT_EQ(s["state"]["received"], p["states_published"]);
  EXPECT_EQ(s["events"]["received"], p["events_published"]);
  EXPECT_EQ(s["state_history"], json::array({"sit", "stand"}));
  EXPECT_EQ(s["events"]["lost"], 0);
  EXPECT_GE(s["events"]["received"].get<int>(), 20);  // the refused "stand" every 250 ms
  EXPECT_TRUE(s["profile_received"].get<bool>());
  EXPECT_GT(s["display_received"].get<int>(), 0);

  // Every tick was offered (decimation 1): consecutive samples are one control period apart,
  // so the topic carries the loop at its full rate, whatever the wall clock did.
  const auto rows = recorded_times(dir / "recording.csv");
  EXPECT_EQ(rows.size(), t["received"].get<std::size_t>());
  const long long period = std::llround(1e9 / rate_hz);
  std::size_t consecutive = 0, wrong_step = 0;
  for (auto it = rows.begin(); std::next(it) != rows.end(); ++it) {
    const auto next = std::next(it);
    if (next->first != it->first + 1) continue;
    ++consecutive;
    if (std::llabs(next->second - it->second - period) > 1) ++wrong_step;
  }
  EXPECT_GT(consecutive, 0u);
  EXPECT_EQ(wrong_step, 0u);
}

TEST(Telemetry, MonitorInAnotherProcessAt100Hz) { run_rate_test(100.0, "rate_100hz"); }
TEST(Telemetry, MonitorInAnotherProcessAt1kHz) { run_rate_test(1000.0, "rate_1khz"); }

TEST(Telemetry, LateMonitorGetsCurrentStateProfileAndRecentEvents) {
  const fs::path dir = work_dir("late_monitor");
  const fs::path cfg = write_file(dir / "telemetry.toml", "[telemetry]\nevent_history = 5\n");
  Process publisher({STANCE_TEST_PUBLISHER, "--rate-hz", "100", "--duration", "14",
                     "--telemetry-config", cfg.string()},
                    dir / "publisher");
  ASSERT_TRUE(publisher.wait_for_output("READY", 30s)) << publisher.err();
  // By 7 s: stand at 0.2 s, its ramp over at 3.2 s, refused stands from 4 s on: > 5 events.
  std::this_thread::sleep_for(7s);
  // 4 s: discovery on a loaded machine (CI runs other tests beside this one) can take a few
  // announcement periods; the publisher runs to 14 s.
  Process monitor(monitor_args(4.0), dir / "monitor");
  ASSERT_EQ(monitor.wait_or_kill(60s), 0) << monitor.err();
  publisher.signal(SIGTERM);
  ASSERT_EQ(publisher.wait_or_kill(60s), 0) << publisher.err();
  json s = tagged_json(monitor.out(), "SUMMARY");
  std::printf("late monitor: %s\n", s.dump().c_str());
  EXPECT_TRUE(s["profile_received"].get<bool>());
  EXPECT_EQ(s["profile_subject"], "S1");
  EXPECT_EQ(s["profile_muscles"].get<std::size_t>(), s1_muscles());
  ASSERT_FALSE(s["state_history"].empty());
  EXPECT_EQ(s["last_state"], "stand");  // the current state
  EXPECT_EQ(s["state"]["lost"], 0);
  EXPECT_GT(s["events"]["first_seq"].get<int>(), 1);  // only the last 5 were kept for it
  EXPECT_GE(s["events"]["received"].get<int>(), 5);
  EXPECT_EQ(s["events"]["lost"], 0);
  EXPECT_GT(s["telemetry"]["received"].get<int>(), 0);
}

TEST(Telemetry, MonitorAnnouncesAFaultAsItHappens) {
  const fs::path dir = work_dir("fault_banner");
  const fs::path script = write_file(dir / "commands.txt", "0.2 stand\n2.0 estop\n");
  std::vector<std::string> m{STANCE_MONITOR, "--duration", "300"};  // not quiet: status lines
  Process monitor(m, dir / "monitor");
  Process publisher({STANCE_TEST_PUBLISHER, "--rate-hz", "100", "--duration", "4", "--commands",
                     script.string(), "--wait-readers", "1"},
                    dir / "publisher");
  ASSERT_EQ(publisher.wait_or_kill(60s), 0) << publisher.err();
  std::this_thread::sleep_for(1s);
  monitor.signal(SIGINT);
  ASSERT_EQ(monitor.wait_or_kill(60s), 0) << monitor.err();
  const std::string out = monitor.out();
  json s = tagged_json(out, "SUMMARY");
  EXPECT_NE(out.find("*** FAULT ***"), std::string::npos) << out;
  EXPECT_GE(s["faults"].get<int>(), 1);
  EXPECT_EQ(s["last_state"], "fault");
  EXPECT_TRUE(s["interrupted"].get<bool>());
  EXPECT_NE(out.find("] stand"), std::string::npos) << "no per-second status line:\n" << out;
}

// `stance run` itself: publishes by default, and refuses remote commanding without security.
TEST(Telemetry, StanceRunPublishesByDefault) {
  const fs::path dir = work_dir("stance_run");
  Process monitor(monitor_args(300.0), dir / "monitor");
  std::this_thread::sleep_for(1s);
  Process run({STANCE_EXE, "run", "--paced", "--duration", "4", "--quiet"}, dir / "run");
  ASSERT_EQ(run.wait_or_kill(60s), 0) << run.err();
  std::this_thread::sleep_for(1s);
  monitor.signal(SIGTERM);
  ASSERT_EQ(monitor.wait_or_kill(60s), 0) << monitor.err();
  json s = tagged_json(monitor.out(), "SUMMARY");
  EXPECT_NE(run.err().find("telemetry: DDS domain 0"), std::string::npos) << run.err();
  EXPECT_GT(s["telemetry"]["received"].get<int>(), 100);
  EXPECT_TRUE(s["profile_received"].get<bool>());
  EXPECT_GE(s["state"]["received"].get<int>(), 1);
}

TEST(Telemetry, StanceRunRefusesRemoteCommandingWithoutSecurity) {
  const fs::path dir = work_dir("stance_run_insecure");
  Process run({STANCE_EXE, "run", "--duration", "1", "--quiet", "--allow-remote-commands"},
              dir / "run");
  EXPECT_EQ(run.wait_or_kill(60s), 2);
  EXPECT_NE(run.err().find("remote commanding requires DDS Security"), std::string::npos)
      << run.err();
  EXPECT_NE(run.err().find("nothing was started"), std::string::npos) << run.err();
  EXPECT_EQ(run.out().find("final state"), std::string::npos) << "the session ran:\n" << run.out();
}

// The example subscriber fastddsgen generates from our IDL, with only its topic name and its
// reader's reliability changed (the template reads "<Type>Topic" reliably; our telemetry is
// best effort), receives rt/stance/telemetry: a subscriber that is not ours can read it.
TEST(Telemetry, FastddsgenExampleSubscriberReceivesTelemetry) {
  const fs::path dir = work_dir("fastddsgen_example");
  const fs::path gen = dir / "gen";
  fs::create_directories(gen);
  const std::string log = " >> '" + (dir / "build.log").string() + "' 2>&1";
  ASSERT_EQ(std::system((std::string(FASTDDSGEN) + " -replace -example CMake -d '" +
                         gen.string() + "' '" + STANCE_TELEMETRY_IDL + "'" + log)
                            .c_str()),
            0);
  const fs::path sub = gen / "TelemetrySubscriber.cxx";
  ASSERT_TRUE(fs::exists(sub)) << "fastddsgen did not generate " << sub;
  ASSERT_EQ(std::system(("sed -i 's|\"TelemetryTopic\"|\"rt/stance/telemetry\"|; "
                         "s|RELIABLE_RELIABILITY_QOS|BEST_EFFORT_RELIABILITY_QOS|' '" +
                         sub.string() + "'")
                            .c_str()),
            0);
  std::stringstream text;
  text << std::ifstream(sub).rdbuf();
  ASSERT_NE(text.str().find("\"rt/stance/telemetry\""), std::string::npos);
  ASSERT_NE(text.str().find("BEST_EFFORT_RELIABILITY_QOS"), std::string::npos);
  ASSERT_EQ(text.str().find("TelemetryTopic"), std::string::npos);
  const std::string cmake = CMAKE_COMMAND;
  ASSERT_EQ(std::system((cmake + " -S '" + gen.string() + "' -B '" + (gen / "build").string() +
                         "' -G Ninja -DCMAKE_BUILD_TYPE=Release" + log)
                            .c_str()),
            0);
  ASSERT_EQ(std::system((cmake + " --build '" + (gen / "build").string() + "' -j2" + log).c_str()),
            0)
      << "see " << (dir / "build.log");

  // The example subscriber runs until Enter: keep its stdin open for 8 s.
  Process example({"/bin/sh", "-c", "sleep 8 | exec '" + (gen / "build" / "Telemetry").string() +
                                        "' subscriber"},
                  dir / "example");
  Process publisher({STANCE_TEST_PUBLISHER, "--rate-hz", "100", "--duration", "6",
                     "--wait-readers", "1"},
                    dir / "publisher");
  ASSERT_EQ(publisher.wait_or_kill(60s), 0) << publisher.err();
  ASSERT_EQ(example.wait_or_kill(60s), 0) << example.err();
  const std::string out = example.out();
  std::size_t received = 0;
  for (std::size_t at = out.find("Sample received, count="); at != std::string::npos;
       at = out.find("Sample received, count=", at + 1)) {
    ++received;
  }
  std::printf("fastddsgen example subscriber: %zu samples\n", received);
  EXPECT_NE(out.find("Subscriber matched."), std::string::npos) << out;
  EXPECT_GT(received, 100u) << out.substr(0, 2000);
}

// --- DDS Security -----------------------------------------------------------------------

struct SecureSession {
  fs::path dir;
  fs::path pki;
  std::unique_ptr<Process> publisher;
};

// A controller with remote commanding on, DDS Security with the controller identity, seated
// (no commands of its own).
SecureSession start_secure_controller(const std::string& name) {
  SecureSession s;
  s.dir = work_dir(name);
  s.pki = make_pki(s.dir);
  const fs::path script = write_file(s.dir / "none.txt", "# no local commands\n");
  s.publisher = std::make_unique<Process>(
      std::vector<std::string>{STANCE_TEST_PUBLISHER, "--rate-hz", "100", "--duration", "60",
                               "--commands", script.string(), "--security",
                               (s.pki / "controller").string(), "--allow-remote-commands"},
      s.dir / "publisher");
  EXPECT_TRUE(s.publisher->wait_for_output("READY", 30s)) << s.publisher->err();
  return s;
}

json stop_controller(SecureSession& s) {
  s.publisher->signal(SIGTERM);
  EXPECT_EQ(s.publisher->wait_or_kill(60s), 0) << s.publisher->err();
  return tagged_json(s.publisher->out(), "PUBLISHER");
}

TEST(TelemetrySecurity, PermittedCommanderChangesTheState) {
  SecureSession s = start_secure_controller("secure_commander");
  Process command({STANCE_COMMAND, "--security", (s.pki / "commander").string(), "--sender",
                   "commander", "--timeout", "20", "stand"},
                  s.dir / "command");
  EXPECT_EQ(command.wait_or_kill(60s), 0) << command.err();
  EXPECT_NE(command.out().find("RESULT acknowledged"), std::string::npos) << command.out();
  Process monitor(monitor_args(3.0, (s.pki / "monitor").string()), s.dir / "monitor");
  ASSERT_EQ(monitor.wait_or_kill(60s), 0) << monitor.err();
  json m = tagged_json(monitor.out(), "SUMMARY");
  json p = stop_controller(s);
  EXPECT_EQ(p["final_state"], "stand");
  EXPECT_EQ(m["last_state"], "stand");
  EXPECT_GT(m["telemetry"]["received"].get<int>(), 0);
  EXPECT_NE(s.publisher->err().find("remote command from commander: stand"), std::string::npos)
      << s.publisher->err();
}

TEST(TelemetrySecurity, ReadOnlyMonitorReceivesTelemetryButCannotCommand) {
  SecureSession s = start_secure_controller("secure_read_only");
  Process monitor(monitor_args(8.0, (s.pki / "monitor").string()), s.dir / "monitor");
  std::this_thread::sleep_for(2s);
  // Authenticated, but its permissions grant no publishing: Fast DDS refuses the writer.
  Process command({STANCE_COMMAND, "--security", (s.pki / "monitor").string(), "--sender",
                   "monitor", "--timeout", "10", "stand"},
                  s.dir / "command");
  EXPECT_EQ(command.wait_or_kill(60s), 3) << command.out() << command.err();
  EXPECT_NE(command.out().find("RESULT not_permitted"), std::string::npos) << command.out();
  ASSERT_EQ(monitor.wait_or_kill(60s), 0) << monitor.err();
  json m = tagged_json(monitor.out(), "SUMMARY");
  json p = stop_controller(s);
  std::printf("read-only monitor: %s\n", m.dump().c_str());
  EXPECT_GT(m["telemetry"]["received"].get<int>(), 100);
  EXPECT_LT(m["telemetry"]["loss_pct"].get<double>(), 1.0);
  EXPECT_TRUE(m["profile_received"].get<bool>());
  EXPECT_EQ(m["state_history"], json::array({"sit"}));
  EXPECT_EQ(p["final_state"], "sit");
  EXPECT_EQ(s.publisher->err().find("remote command from"), std::string::npos);
}

TEST(TelemetrySecurity, UnauthenticatedParticipantReceivesNothingAndCannotCommand) {
  SecureSession s = start_secure_controller("secure_unauthenticated");
  // A permitted monitor alongside shows the controller is publishing all along.
  Process witness(monitor_args(9.0, (s.pki / "monitor").string()), s.dir / "witness");
  Process intruder(monitor_args(8.0), s.dir / "intruder");
  Process command({STANCE_COMMAND, "--sender", "intruder", "--timeout", "6", "stand"},
                  s.dir / "command");
  EXPECT_EQ(command.wait_or_kill(60s), 4) << command.out() << command.err();  // no_controller
  ASSERT_EQ(intruder.wait_or_kill(60s), 0) << intruder.err();
  ASSERT_EQ(witness.wait_or_kill(60s), 0) << witness.err();
  json in = tagged_json(intruder.out(), "SUMMARY");
  json w = tagged_json(witness.out(), "SUMMARY");
  json p = stop_controller(s);
  std::printf("intruder: %s\nwitness: %s\n", in.dump().c_str(), w.dump().c_str());
  EXPECT_EQ(in["telemetry"]["received"], 0);
  EXPECT_EQ(in["state"]["received"], 0);
  EXPECT_EQ(in["events"]["received"], 0);
  EXPECT_FALSE(in["profile_received"].get<bool>());
  EXPECT_EQ(in["display_received"], 0);
  EXPECT_GT(w["telemetry"]["received"].get<int>(), 100);
  EXPECT_EQ(w["state_history"], json::array({"sit"}));
  EXPECT_EQ(p["final_state"], "sit");
  EXPECT_EQ(s.publisher->err().find("remote command from"), std::string::npos);
}

TEST(TelemetrySecurity, RemoteCommandingWithoutSecurityRefusesToStart) {
  const fs::path dir = work_dir("refuse_insecure_commanding");
  Process publisher({STANCE_TEST_PUBLISHER, "--duration", "5", "--allow-remote-commands"},
                    dir / "publisher");
  EXPECT_EQ(publisher.wait_or_kill(30s), 2);
  EXPECT_NE(publisher.err().find("remote commanding requires DDS Security"), std::string::npos)
      << publisher.err();
  EXPECT_EQ(publisher.out().find("READY"), std::string::npos);
}

}  // namespace
