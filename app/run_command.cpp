#include "app/run_command.hpp"

#include <fmt/format.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <deque>
#include <limits>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <thread>

#include "app/can_session.hpp"
#include "app/command_script.hpp"
#include "app/console_input.hpp"
#include "app/loop_watchdog.hpp"
#include "app/realtime.hpp"
#include "app/terminal.hpp"
#include "app/recorder.hpp"
#include "app/recording_file.hpp"
#include "app/session_summary.hpp"
#include "app/sim_session.hpp"
#include "app/status_line.hpp"
#include "config/identity_hash.hpp"
#include "config/load.hpp"
#include "safety/safety_config_load.hpp"
#include "telemetry/launch.hpp"

namespace stance::app {

namespace {

void print_events(const ControlLoop& loop) {
  for (const states::Event& e : loop.events()) {
    std::fprintf(stderr, "%s\n", format_event(e).c_str());
  }
}

}  // namespace

namespace {

std::atomic<bool> g_interrupted{false};
void on_sigint(int) { g_interrupted = true; }

// Where the operator's commands come from: a timed script or the interactive console.
class CommandFeed {
 public:
  explicit CommandFeed(std::vector<TimedCommand> script) : pending_(script.begin(), script.end()) {}
  CommandFeed() : console_(std::make_unique<Console>()) {}

  bool interactive() const { return console_ != nullptr; }

  // At most one command per tick; an e-stop jumps the queue.
  std::optional<states::Command> next(Nanos t) {
    if (console_) {
      poll_console();
      if (console_->queue.empty()) return std::nullopt;
      states::Command c = console_->queue.front();
      console_->queue.pop_front();
      return c;
    }
    if (pending_.empty() || pending_.front().t > t) return std::nullopt;
    states::Command c = pending_.front().command;
    pending_.pop_front();
    return c;
  }

  bool quit_requested() const { return console_ && console_->quit; }
  bool input_closed() const { return console_ && console_->terminal.eof(); }
  bool is_tty() const { return console_ && console_->terminal.is_tty(); }
  std::string pending_line() const { return console_ ? console_->input.pending_line() : ""; }
  void refuse_quit() { if (console_) console_->quit = false; }

 private:
  struct Console {
    RawTerminal terminal;
    ConsoleInput input;
    std::deque<states::Command> queue;
    bool quit = false;
  };

  void poll_console() {
    while (std::optional<char> c = console_->terminal.read_byte()) {
      if ((*c == '\n' || *c == '\r') && (console_->input.pending_line() == "quit" ||
                                         console_->input.pending_line() == "q")) {
        console_->input = ConsoleInput{};
        console_->quit = true;
        continue;
      }
      std::optional<ConsoleInput::Result> r = console_->input.feed(*c);
      if (!r) continue;
      if (!r->command) {
        std::fprintf(stderr, "\n%s\n", r->error.c_str());
        continue;
      }
      if (r->command->kind == states::Command::Kind::estop) {
        console_->queue.push_front(*r->command);
      } else {
        console_->queue.push_back(*r->command);
      }
    }
  }

  std::deque<TimedCommand> pending_;
  std::unique_ptr<Console> console_;
};

bool seated_and_still(const states::Decision& d) {
  return d.state == states::State::sit && !d.ramp;
}

// What `stance-design identify` must know about a recording that the CSV does not say: who
// was recorded with which electrodes, and (simulated) with which seed and subject model (for
// rung 2 with the engine's model text, so the run can be rebuilt).
RecordingSidecar session_sidecar(const RunOptions& opt, const config::Profile& profile,
                                 const SimSession* sim_session) {
  RecordingSidecar s;
  s.stance_version = STANCE_VERSION;
  if (sim_session != nullptr) {  // on hardware there is no simulated subject
    s.seed = opt.seed;
    s.model = sim_session->world().model();
    s.mjcf = sim_session->world().engine_model();
  }
  s.command_line = opt.command_line;
  s.subject = profile.subject.name;
  s.identity_hash = config::identity_hash(profile);
  s.drivers = opt.drivers;
  return s;
}

}  // namespace

int run_session(const RunOptions& opt) {
  const config::Profile profile = config::load_profile_by_name(opt.subject, opt.limits_file);
  // Checked before anything starts: remote commanding without DDS Security is refused here.
  const telemetry::TelemetryConfig telemetry_config =
      telemetry::resolve_telemetry_config(opt.telemetry, profile.control.rate_hz);

  const bool interactive = opt.interactive;
  if (opt.rt_priority != 0 && !(opt.paced || interactive || opt.drivers == "can")) {
    throw std::runtime_error("--rt-priority needs a real-time run (--paced, --interactive or "
                             "--drivers can): a lock-step run has no deadlines to keep");
  }
  std::vector<TimedCommand> script;
  if (!interactive) {
    script = opt.commands_file.empty() ? builtin_session(profile, opt.seed)
                                       : load_command_script(opt.commands_file);
  }
  std::optional<double> duration_s = opt.duration_s;
  if (!duration_s && !interactive) {
    duration_s = opt.commands_file.empty()
                     ? builtin_session_length_s(profile)
                     : (script.empty() ? 10.0 : to_seconds(script.back().t) + 5.0);
  }

  sim::SimOptions sim_options;
  sim_options.seed = opt.seed;
  sim_options.walker = opt.walker;
  sim_options.arm_support = opt.arm_support;
  sim_options.model = opt.model.value_or(sim::SubjectModel::two_plane);
  LoopOptions loop_options;
  loop_options.stimulation = opt.stimulation;
  loop_options.gain_scale = opt.gain_scale;
  // config/safety.toml when present (it states the defaults; a site may change it).
  if (std::filesystem::exists(safety::default_safety_config_path())) {
    loop_options.safety = safety::load_safety_config(safety::default_safety_config_path());
  }
  // --drivers can: the CAN devices are real (or stance-devsim's); the session paces itself on
  // the bus clock and knows nothing of the subject's body (no truth, no sim options).
  const bool can_drivers = opt.drivers == "can";
  if (!can_drivers && opt.can_time_scale != 1.0) {
    throw std::runtime_error("--can-time-scale applies to --drivers can only");
  }
  if (can_drivers && !opt.walker) {
    throw std::runtime_error("--no-walker configures the simulated subject; with --drivers can "
                             "the subject is not simulated here (give it to stance-devsim)");
  }
  if (can_drivers && opt.model) {
    throw std::runtime_error("--model selects the simulated subject; with --drivers can the "
                             "subject is not simulated here");
  }
  std::unique_ptr<SimSession> sim_session;
  std::unique_ptr<SocketCanSession> can_session;
  if (can_drivers) {
    can_session = std::make_unique<SocketCanSession>(profile, opt.can_if, loop_options,
                                                     opt.can_time_scale, opt.rt_priority > 0);
  } else {
    sim_session = std::make_unique<SimSession>(profile, sim_options, loop_options);
  }
  Session& session = can_drivers ? static_cast<Session&>(*can_session) : *sim_session;

  std::unique_ptr<CsvRecorder> recorder;
  if (!opt.record_file.empty()) {
    recorder = start_recording(opt.record_file, profile,
                               session_sidecar(opt, profile, sim_session.get()));
  }
  // The publisher owns its thread; the loop only offers (never blocks) and polls commands.
  const std::unique_ptr<telemetry::TelemetryPublisher> telemetry =
      telemetry::start_telemetry(telemetry_config, profile);

  CommandFeed feed = interactive ? CommandFeed() : CommandFeed(std::move(script));
  const bool paced = (opt.paced || interactive) && !can_drivers;  // a CAN session paces itself
  if (interactive) {
    std::signal(SIGINT, on_sigint);
    std::fprintf(stderr,
                 "interactive: type a command and Enter (stand, sit, lean <posture>, erect, "
                 "pull <FO|BA|RI|LE> <pct_bw>, feedback on|off, ack, estop);\n"
                 "SPACE or ESC is estop at once; 'quit' when seated.\n");
  }

  const auto wall_start = std::chrono::steady_clock::now();
  const auto wall_ns = [wall_start] {
    return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() -
                                                                 wall_start).count();
  };
  // Real time: once every other thread (telemetry, DDS) has started, since threads inherit
  // the policy of their creator; the watchdog thread, created next, one above the loop.
  if (opt.rt_priority > 0) enter_realtime(opt.rt_priority + 1);
  std::unique_ptr<LoopWatchdog> watchdog;
  if (paced && sim_session) watchdog = std::make_unique<LoopWatchdog>(sim_session->loop(), wall_ns);
  if (opt.rt_priority > 0) set_thread_fifo_priority(opt.rt_priority);
  TickTiming sim_timing;  // the paced simulated session's; a CAN session measures its own
  sim_timing.period = control_period(profile.control.rate_hz);

  SummaryBuilder summary;
  // Without a duration (interactive) the session runs until the operator quits when seated.
  const bool open_ended = !duration_s.has_value();
  const Nanos end = open_ended ? std::numeric_limits<Nanos>::max() : from_seconds(*duration_s);
  Nanos next_status = 0;
  bool stopping = false;

  for (Nanos t = session.next_time(); t <= end; t = session.next_time()) {
    std::optional<states::Command> cmd = feed.next(t);
    if (!cmd && telemetry) cmd = telemetry->poll_command();
    if (g_interrupted.exchange(false)) {
      states::Command estop;
      estop.kind = states::Command::Kind::estop;
      cmd = estop;  // Ctrl-C stops stimulation first, then the program
      stopping = true;
    }
    Nanos started = 0;
    if (paced) {
      std::this_thread::sleep_until(wall_start + std::chrono::nanoseconds(t));
      started = wall_ns();
    }
    if (watchdog) watchdog->before_tick();
    const TickRecord& rec = session.step(cmd);
    if (watchdog) watchdog->after_tick();
    if (paced) {
      const Nanos took = wall_ns() - started;
      sim_timing.add(started - t, took);
      // Under SCHED_FIFO a tick longer than its period is the loop's own doing: the overrun
      // check (loop_overrun) sees it at the next tick. Time-shared, it is only measured.
      if (opt.rt_priority > 0) sim_session->loop().note_tick_duration(took);
    }
    if (telemetry) telemetry->offer(rec, session.loop().decision(), session.loop().events());
    if (interactive && feed.is_tty() && !session.loop().events().empty()) std::fputc('\n', stdout);
    print_events(session.loop());
    if (recorder) recorder->write(rec);
    summary.add(rec);
    if (interactive && feed.is_tty()) {
      if (rec.t >= next_status) {
        std::printf("\r%s  > %s\x1b[K", format_status_line(rec).c_str(), feed.pending_line().c_str());
        std::fflush(stdout);
        next_status += kNanosPerSecond / 10;
      }
    } else if (!opt.quiet && rec.t >= next_status) {
      std::printf("%s\n", format_status_line(rec).c_str());
      std::fflush(stdout);
      next_status += kNanosPerSecond;
    }
    if (stopping) break;
    if (feed.quit_requested() || (feed.input_closed() && open_ended)) {
      if (seated_and_still(session.loop().decision())) break;
      if (feed.quit_requested()) {
        std::fprintf(stderr, "\nquit refused: the subject is not seated with stimulation off "
                             "(sit first, or estop)\n");
        feed.refuse_quit();
      }
    }
  }
  // The loop has ended: no deadline is pending, and shutting down (telemetry, files) may take
  // longer than the watchdog's margin.
  watchdog.reset();
  if (interactive && feed.is_tty()) std::fputc('\n', stdout);
  if (recorder) recorder->close();
  if (telemetry) {
    const telemetry::PublisherStats ts = telemetry->shutdown();
    std::fprintf(stderr, "telemetry: %llu samples published, %llu dropped by the queue\n",
                 static_cast<unsigned long long>(ts.published),
                 static_cast<unsigned long long>(ts.dropped));
  }

  if (sim_session) {
    const sim::Truth& truth = sim_session->world().truth();
    summary.set_fall(truth.fallen ? std::optional<double>(to_seconds(truth.fell_at)) : std::nullopt,
                     truth.fall_reason);
  } else {
    summary.set_fall(std::nullopt, "");  // hardware reports no falls: staff and harness do
    const can::ProtocolErrors& rejected = can_session->can().master().endpoint().errors();
    if (rejected.total() > 0) {
      std::fprintf(stderr, "CAN session: %llu frames rejected (%llu undocumented)\n",
                   static_cast<unsigned long long>(rejected.total()),
                   static_cast<unsigned long long>(rejected.undocumented()));
    }
    if (const std::uint64_t n = can_session->can().drivers().stimulator->incomplete_status_sets(); n > 0) {
      std::fprintf(stderr, "CAN session: %llu stimulator status sets incomplete (a status frame "
                           "lost; their readback was not used)\n",
                   static_cast<unsigned long long>(n));
    }
    if (const std::uint64_t n = can_session->can().drivers().stimulator->keepalive_takeovers(); n > 0) {
      std::fprintf(stderr, "CAN session: stimulator taken over from its keep-alive hold %llu "
                           "time(s) (NMT start at the held output)\n",
                   static_cast<unsigned long long>(n));
    }
    if (can_session->can().skipped_ticks() > 0) {
      std::fprintf(stderr, "CAN session: %llu periods skipped to catch up with the bus clock\n",
                   static_cast<unsigned long long>(can_session->can().skipped_ticks()));
    }
  }
  SessionSummary s = summary.finish();
  if (sim_session) s.model = sim_session->world().model();
  if (can_session) {
    s.timing = summarize(can_session->can().timing(), opt.rt_priority);
  } else if (paced) {
    s.timing = summarize(sim_timing, opt.rt_priority);
  }
  std::printf("%s", format_summary(s).c_str());
  if (!opt.summary_json_file.empty()) {
    std::ofstream out(opt.summary_json_file);
    out << to_json(s);
    if (!out) {
      std::fprintf(stderr, "error: cannot write summary '%s'\n", opt.summary_json_file.c_str());
      return 1;
    }
  }
  return 0;
}

}  // namespace stance::app
