// stance-monitor: watches a running stance from another process or machine (issue 5,
// "Monitor and recorder"). A status line per second, every telemetry sample to CSV with
// --record, faults printed prominently as they happen, and at the end the counts of samples
// received and lost (gaps in each topic's sequence numbers), also as one JSON line:
//   SUMMARY {"telemetry":{"received":...,"lost":...,"loss_pct":...},"state":{...},...}
// Read-only: it creates no writer at all (with DDS Security, a monitor identity's
// permissions allow subscribing only).
#include <CLI/CLI.hpp>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

#include "config/load.hpp"
#include "telemetry/monitor_stats.hpp"
#include "telemetry/subscriber.hpp"
#include "telemetry/telemetry_config.hpp"
#include "telemetry/telemetry_csv.hpp"

namespace {

using namespace stance;
using namespace stance::telemetry;

std::atomic<bool> g_stop{false};
constexpr std::size_t kMaxEventCommands = 1000;  // keeps the summary line bounded
void on_signal(int) { g_stop = true; }

// Everything the handlers update; they run on DDS threads, the status line on main.
struct Monitor {
  std::mutex mutex;
  MonitorSummary summary;
  std::optional<msg::Telemetry> latest;
  std::uint64_t received_at_last_status = 0;
  std::unique_ptr<TelemetryCsv> csv;
  bool quiet = false;
};

void announce_fault(const std::string& what) {
  // Prominent on a terminal and in a log alike: a banner on both streams.
  const std::string line = "\n*** FAULT *** " + what + "\n";
  std::fputs(line.c_str(), stdout);
  std::fflush(stdout);
  std::fputs(line.c_str(), stderr);
}

void print_status(Monitor& m, double elapsed_s) {
  std::lock_guard lock(m.mutex);
  const MonitorSummary& s = m.summary;
  const std::uint64_t rate = s.telemetry.received() - m.received_at_last_status;
  m.received_at_last_status = s.telemetry.received();
  if (m.quiet) return;
  if (!m.latest) {
    std::printf("[%6.1f s] waiting for rt/stance/telemetry (state: %s, profile: %s)\n", elapsed_s,
                s.last_state.empty() ? "-" : s.last_state.c_str(),
                s.profile_received ? s.profile_subject.c_str() : "-");
  } else {
    const msg::Telemetry& t = *m.latest;
    std::printf(
        "[%6.1f s] %-11s t=%8.2f s  %4llu/s lost %llu dropped %llu  CoP %s(%6.1f, %6.1f) mm "
        "target (%6.1f, %6.1f)  Fz L/R %5.0f/%5.0f N  walker %5.1f N  events %llu\n",
        elapsed_s, t.state().c_str(), static_cast<double>(t.t_ns()) * 1e-9,
        static_cast<unsigned long long>(rate), static_cast<unsigned long long>(s.telemetry.lost()),
        static_cast<unsigned long long>(s.publisher_dropped), t.cop_valid() ? "" : "INVALID ",
        t.cop_mm().x(), t.cop_mm().y(), t.target_mm().x(), t.target_mm().y(), t.fz_left_n(),
        t.fz_right_n(), t.walker_n().z(), static_cast<unsigned long long>(s.events.received()));
  }
  std::fflush(stdout);
}

SubscriberHandlers handlers(Monitor& m) {
  SubscriberHandlers h;
  h.telemetry = [&m](const msg::Telemetry& t) {
    std::lock_guard lock(m.mutex);
    m.summary.telemetry.add(t.seq());
    m.summary.publisher_dropped = t.dropped();
    m.latest = t;
    if (m.csv) m.csv->write(t);
  };
  h.state = [&m](const msg::SupervisorState& s) {
    std::lock_guard lock(m.mutex);
    m.summary.states.add(s.seq());
    const std::string state = s.state().to_string();
    if (state == "fault" && m.summary.last_state != "fault") {
      ++m.summary.faults;
      announce_fault("state fault (" + s.action().to_string() + "): " + s.reason_name().to_string() +
                     ": " + s.reason_text().to_string());
    }
    if (m.summary.state_history.empty() || m.summary.state_history.back() != state) {
      m.summary.state_history.push_back(state);
    }
    m.summary.last_state = state;
  };
  h.event = [&m](const msg::Event& e) {
    std::lock_guard lock(m.mutex);
    m.summary.events.add(e.seq());
    if (!e.command_text().to_string().empty() &&
        m.summary.event_commands.size() < kMaxEventCommands) {
      m.summary.event_commands.push_back(e.command_text().to_string());
    }
    const std::string kind = e.kind().to_string();
    if (kind == "fault_raised") {
      ++m.summary.faults;
      announce_fault("raised at t=" + std::to_string(static_cast<double>(e.t_ns()) * 1e-9) +
                     " s: " + e.reason_name().to_string() + ": " + e.reason_text().to_string());
    } else if (!m.quiet) {
      std::printf("event %-13s t=%8.2f s %s -> %s  %s: %s%s%s\n", kind.c_str(),
                  static_cast<double>(e.t_ns()) * 1e-9, e.from_state().c_str(),
                  e.to_state().c_str(), e.reason_name().c_str(), e.reason_text().c_str(),
                  e.command_text().size() ? "  [" : "",
                  e.command_text().size() ? (e.command_text().to_string() + "]").c_str() : "");
      std::fflush(stdout);
    }
  };
  h.profile = [&m](const msg::Profile& p) {
    std::lock_guard lock(m.mutex);
    m.summary.profile_received = true;
    m.summary.profile_subject = p.subject().to_string();
    m.summary.profile_muscles = p.muscles().size();
    if (m.csv) m.csv->set_profile(p);
  };
  h.display = [&m](const msg::DisplayState&) {
    std::lock_guard lock(m.mutex);
    ++m.summary.display_received;
  };
  h.frame = [&m](const msg::DisplayFrame&) {
    std::lock_guard lock(m.mutex);
    ++m.summary.frames_received;
  };
  return h;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App cli{"stance-monitor: watch and record a running stance over DDS (read-only)"};
  std::string config_file;
  std::optional<int> domain;
  std::string transport;
  std::string interface;
  std::string security_dir;
  std::string record_file;
  std::string summary_file;
  std::optional<double> duration_s;
  bool quiet = false;
  cli.add_option("--telemetry-config", config_file,
                 "TOML file with a [telemetry] table (domain, transport, security)");
  cli.add_option("--domain", domain, "DDS domain id (default 0)")->check(CLI::Range(0, kMaxDomainId));
  cli.add_option("--transport", transport, "builtin | shm | udp | loopback")
      ->check(CLI::IsMember({"builtin", "shm", "udp", "loopback"}));
  cli.add_option("--interface", interface, "Network interface for --transport udp");
  cli.add_option("--security", security_dir,
                 "Identity directory (scripts/security/make-lab-pki) for DDS Security");
  cli.add_option("--record", record_file, "Write every telemetry sample to this CSV file");
  cli.add_option("--summary-json", summary_file, "Also write the summary JSON to this file");
  cli.add_option("--duration", duration_s, "Stop after this many seconds (default: until Ctrl-C)")
      ->check(CLI::PositiveNumber);
  cli.add_flag("--quiet", quiet, "No status lines or event lines (faults and summary still)");
  CLI11_PARSE(cli, argc, argv);

  try {
    TelemetryConfig config =
        config_file.empty() ? TelemetryConfig{} : load_telemetry_config(config_file);
    ParticipantConfig& pc = config.participant;
    pc.name = "stance-monitor";
    if (domain) pc.domain_id = *domain;
    if (!transport.empty()) pc.transport = *parse_transport(transport);
    if (!interface.empty()) pc.interface = interface;
    if (!security_dir.empty()) pc.security.directory = security_dir;
    validate_participant(pc, config_file.empty() ? "(command line)" : config_file);

    Monitor m;
    m.quiet = quiet;
    if (!record_file.empty()) m.csv = std::make_unique<TelemetryCsv>(record_file);
    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);

    const auto start = std::chrono::steady_clock::now();
    auto next_status = start + std::chrono::seconds(1);
    {
      TelemetrySubscriber subscriber(pc, handlers(m));
      std::fprintf(stderr, "stance-monitor: domain %d, transport %s%s\n", pc.domain_id,
                   to_string(pc.transport).c_str(), pc.security.enabled() ? ", DDS Security" : "");
      while (!g_stop) {
        const auto now = std::chrono::steady_clock::now();
        const double elapsed = std::chrono::duration<double>(now - start).count();
        if (duration_s && elapsed >= *duration_s) break;
        if (now >= next_status) {
          print_status(m, elapsed);
          next_status += std::chrono::seconds(1);
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
      }
    }  // no handler runs after this

    MonitorSummary& s = m.summary;
    s.duration_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    s.interrupted = g_stop.load();
    if (m.csv) m.csv->close();
    std::printf(
        "\nstance-monitor: telemetry %llu received, %llu lost (%.3f %%), %llu dropped by the "
        "publisher; state %llu received, %llu lost; events %llu received, %llu lost; "
        "faults %llu\n",
        static_cast<unsigned long long>(s.telemetry.received()),
        static_cast<unsigned long long>(s.telemetry.lost()), 100.0 * s.telemetry.loss_fraction(),
        static_cast<unsigned long long>(s.publisher_dropped),
        static_cast<unsigned long long>(s.states.received()),
        static_cast<unsigned long long>(s.states.lost()),
        static_cast<unsigned long long>(s.events.received()),
        static_cast<unsigned long long>(s.events.lost()),
        static_cast<unsigned long long>(s.faults));
    const std::string json = s.to_json().dump();
    std::printf("SUMMARY %s\n", json.c_str());
    std::fflush(stdout);
    if (!summary_file.empty()) {
      std::ofstream out(summary_file);
      out << json << '\n';
      if (!out) {
        std::fprintf(stderr, "error: cannot write '%s'\n", summary_file.c_str());
        return 1;
      }
    }
    return 0;
  } catch (const config::ConfigError& e) {
    std::fprintf(stderr, "configuration rejected:\n%s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
}
