#include "app/scenario_runner.hpp"

#include "config/identity_hash.hpp"

#include <algorithm>
#include <deque>
#include <memory>
#include <stdexcept>

#include <fmt/format.h>

#include "app/recorder.hpp"
#include "app/sim_session.hpp"
#include "config/identity_hash.hpp"
#include "sim/fault_injection/estop_button.hpp"
#include "sim/fault_injection/fault_injector.hpp"

namespace stance::app {

bool ScenarioRun::passed() const {
  for (const ExpectationResult& r : results) {
    if (!r.passed) return false;
  }
  return true;
}

namespace {

// What the run looks like at one instant, for the judge.
class Observer {
 public:
  Observer(SimSession& session, const sim::faults::FaultInjector& injector)
      : session_(session), injector_(injector) {}

  // `watchdog_hold`: during a stall, the watchdog has written its hold-baseline command.
  Observation observe(std::uint64_t instant, bool loop_ran, bool watchdog_hold = false) {
    Observation o;
    const states::Decision& d = session_.loop().decision();
    o.t = session_.now();
    o.tick = instant;
    o.loop_ran = loop_ran;
    o.state = d.state;
    o.ramp = d.ramp;
    o.action = d.action;
    if (watchdog_hold) o.action = std::max(o.action, safety::FaultAction::hold_baseline);
    o.why = d.why.text;
    if (loop_ran) {
      const TickRecord& rec = session_.loop().last();
      o.closed_loop = rec.closed_loop;
      o.floor_mode = rec.blending                                   ? safety::FloorMode::blend
                     : rec.controller == config::ControllerMode::joint ? safety::FloorMode::joint
                                                                     : safety::FloorMode::cop;
      d.baseline_at(o.t, o.baseline_us);
      const safety::SafetyFlags& flags = session_.loop().safety().flags();
      for (std::size_t k = 0; k < safety::kFlagCount; ++k) {
        if (flags.flags[k].raised) o.flags.push_back(static_cast<safety::FlagId>(k));
      }
    }
    if (const auto& cmd = injector_.stimulator()->last_command()) {
      o.command = &*cmd;
      o.new_command = !have_sequence_ || cmd->sequence() != last_sequence_ ||
                      cmd->stamp() != last_stamp_;
      have_sequence_ = true;
      last_sequence_ = cmd->sequence();
      last_stamp_ = cmd->stamp();
    }
    for (const sim::MuscleUnit& u : session_.world().muscles().units()) {
      o.delivered_pw_us.push_back(u.applied_pw_us);
    }
    const sim::Truth& truth = session_.world().truth();
    o.fallen = truth.fallen;
    o.fall_reason = truth.fall_reason;
    if (const auto& fault = session_.world().engine_fault()) o.subject_fault = *fault;
    return o;
  }

 private:
  SimSession& session_;
  const sim::faults::FaultInjector& injector_;
  bool have_sequence_ = false;
  std::uint64_t last_sequence_ = 0;
  Nanos last_stamp_ = 0;
};

}  // namespace

ScenarioRun run_scenario(const Scenario& scenario, const config::Profile& profile,
                         const ScenarioRunOptions& options) {
  check_scenario_model(scenario);
  sim::faults::FaultInjector injector(scenario.faults(), scenario.seed);
  sim::SimOptions sim_options;
  sim_options.seed = scenario.seed;
  sim_options.walker = scenario.walker;
  sim_options.model = scenario.model;
  LoopOptions loop_options;
  loop_options.stimulation = scenario.stimulation;
  SimSession session(profile, sim_options, loop_options,
                     [&injector](drivers::DriverSet& set, sim::Subject& world) {
                       injector.install(set, world);
                     });
  // The e-stop button beside the console: in simulation a scenario event (estop_input press).
  sim::faults::SimEstopButton estop(injector, session.world());
  if (estop.configure() != drivers::IoResult::ok || estop.activate() != drivers::IoResult::ok) {
    throw std::runtime_error("simulated e-stop button failed to start: " + estop.last_error());
  }
  session.loop().attach_estop_input(&estop);
  std::unique_ptr<CsvRecorder> recorder;
  if (options.record_file) {
    RecordingSidecar sidecar;
    sidecar.stance_version = STANCE_VERSION;
    sidecar.seed = scenario.seed;
    sidecar.command_line = options.command_line;
    sidecar.subject = profile.subject.name;
    sidecar.identity_hash = config::identity_hash(profile);
    sidecar.drivers = "sim";
    sidecar.model = session.world().model();
    sidecar.mjcf = session.world().engine_model();
    recorder = start_recording(*options.record_file, profile, sidecar);
  }

  ExpectationJudge judge(scenario, profile);
  Observer observer(session, injector);
  ScenarioRun run;
  std::deque<const ScenarioEvent*> commands;
  for (const ScenarioEvent& e : scenario.events) {
    if (e.command) commands.push_back(&e);
  }

  std::uint64_t instant = 0;
  Nanos stalled_since = -1;     // the first missed tick of the stall under way; -1: none
  bool watchdog_fired = false;         // during that stall
  for (Nanos t = session.next_time(); t <= scenario.duration; t = session.next_time(), ++instant) {
    // Engine corruption goes into the state the subject has reached (the last instant's time,
    // at or after the fault's onset), so the engine integrates it on its way to t and the
    // sensors read at t see the subject's fault.
    for (const sim::faults::FaultSpec* f : injector.corrupt_subject_until(session.now())) {
      run.notes.push_back(fmt::format("{}: written into the subject's engine state at {:.3f} s",
                                      f->describe(), to_seconds(session.now())));
    }
    if (injector.loop_stalled(t)) {
      if (stalled_since < 0) stalled_since = t;
      if (session.stall_tick()) {
        watchdog_fired = true;
        run.notes.push_back(fmt::format(
            "the control loop missed its ticks from {:.3f} s; the watchdog wrote hold_baseline "
            "at {:.3f} s", to_seconds(stalled_since), to_seconds(t)));
      }
      ++run.ticks_stalled;
      judge.observe(observer.observe(instant, false, watchdog_fired));
      continue;
    }
    if (stalled_since >= 0) {
      // The tick that should have run at the stall's start finished only now: the overrun
      // check of this tick sees that duration.
      session.loop().note_tick_duration(t - stalled_since);
      stalled_since = -1;
      watchdog_fired = false;
    }
    std::optional<states::Command> command;
    if (!commands.empty() && commands.front()->t <= t) {
      const ScenarioEvent& e = *commands.front();
      if (t - e.t >= session.period()) {
        // One command per tick: a command behind another (or behind a stall) waits its turn.
        run.notes.push_back(fmt::format("{} '{}' (t_s = {:g}) reached the loop at {:.3f} s", e.key,
                                        e.command_text, to_seconds(e.t), to_seconds(t)));
      }
      command = e.command;
      commands.pop_front();
    }
    const TickRecord& rec = session.step(command);
    ++run.ticks_run;
    if (recorder) recorder->write(rec);
    const auto& events = session.loop().events();
    run.events.insert(run.events.end(), events.begin(), events.end());
    Observation obs = observer.observe(instant, true);
    for (const states::Event& e : events) obs.reasons.push_back(e.why.code);
    judge.observe(obs);
  }
  if (recorder) recorder->close();
  for (const sim::faults::FaultSpec* f : injector.unwritten_subject_faults()) {
    run.notes.push_back(fmt::format("{}: never written: the subject was not standing (its engine "
                                    "integrates only then) from the onset to the end",
                                    f->describe()));
  }
  for (const ScenarioEvent* e : commands) {
    run.notes.push_back(fmt::format("{} '{}' (t_s = {:g}) never reached the loop", e->key,
                                    e->command_text, to_seconds(e->t)));
  }
  run.results = judge.results();
  const sim::Truth& truth = session.world().truth();
  run.fell = truth.fallen;
  run.fell_at = truth.fell_at;
  run.fall_reason = truth.fall_reason;
  if (const auto& fault = session.world().engine_fault()) run.engine_fault = *fault;
  return run;
}

namespace {

// The [[at]] entry a detection answers: the latest fault (else command) at or before t.
const ScenarioEvent* cause_before(const Scenario& s, Nanos t) {
  const ScenarioEvent* fault = nullptr;
  const ScenarioEvent* command = nullptr;
  for (const ScenarioEvent& e : s.events) {
    if (e.t > t) break;
    (e.fault ? fault : command) = &e;
  }
  return fault ? fault : command;
}

std::string event_line(const states::Event& e) {
  std::string line = fmt::format("    {:8.3f} s  {:<13}", to_seconds(e.t), states::to_string(e.kind));
  if (e.kind == states::Event::Kind::transition || e.kind == states::Event::Kind::fault_raised) {
    line += fmt::format(" {} -> {}", states::to_string(e.from), states::to_string(e.to));
  } else {
    line += fmt::format(" in {}", states::to_string(e.from));
  }
  if (!e.command.empty()) line += fmt::format(" ['{}']", e.command);
  line += fmt::format(" {}", states::to_string(e.why.code));
  if (!e.why.text.empty()) line += ": " + e.why.text;
  return line;
}

}  // namespace

std::string format_report(const Scenario& s, const ScenarioRun& run, bool events) {
  std::string out = fmt::format("scenario {}\n", s.file.string());
  if (!s.description.empty()) out += fmt::format("  {}\n", s.description);
  out += fmt::format("  subject {}, model {}, seed {}, {:g} s, {} ticks run, {} stalled\n",
                     s.subject, sim::to_string(s.model), s.seed, to_seconds(s.duration),
                     run.ticks_run, run.ticks_stalled);
  for (const ScenarioEvent& e : s.events) {
    if (e.fault) out += fmt::format("  fault    {}: {}\n", e.key, e.fault->describe());
  }
  if (events && !run.events.empty()) {
    out += "  events:\n";
    for (const states::Event& e : run.events) out += event_line(e) + "\n";
  }
  for (const std::string& n : run.notes) out += fmt::format("  note     {}\n", n);

  std::size_t failed = 0;
  for (const ExpectationResult& r : run.results) {
    const Expectation& x = *r.expectation;
    std::string line = fmt::format("  {}  {} {}", r.passed ? "PASS" : "FAIL", x.key, x.describe());
    if (x.within && r.passed) {
      line += fmt::format(": first at {:.3f} s (tick {})", to_seconds(r.at->t), r.at->tick);
      if (const ScenarioEvent* cause = cause_before(s, r.at->t)) {
        line += fmt::format(", {:.0f} ms after {} ({})", to_seconds(r.at->t - cause->t) * 1e3,
                            cause->key,
                            cause->fault ? cause->fault->describe() : "'" + cause->command_text + "'");
      }
    } else if (x.within) {
      line += ": never reached; " + r.detail;
    } else if (!r.passed) {
      line += fmt::format(": first violation at {:.3f} s (tick {}): {}", to_seconds(r.at->t),
                          r.at->tick, r.detail);
    } else {
      line += ": held at every tick";
    }
    out += line + "\n";
    failed += r.passed ? 0 : 1;
  }
  out += run.fell ? fmt::format("  subject FELL at {:.3f} s: {}\n", to_seconds(run.fell_at),
                                run.fall_reason)
                  : std::string("  subject stayed up\n");
  if (!run.engine_fault.empty()) out += fmt::format("  subject engine fault: {}\n", run.engine_fault);
  out += failed == 0 ? fmt::format("  result: PASS ({} expectations)\n", run.results.size())
                     : fmt::format("  result: FAIL ({} of {} expectations failed)\n", failed,
                                   run.results.size());
  return out;
}

}  // namespace stance::app
