// Speed of the whole loop (numbers go in the closing notes, never into timed assertions):
// one control tick against the simulated drivers, the sensor-sample-to-stimulator-command
// latency inside a tick, a 60 s session in lock-step, and a whole seed 001 protocol.
#include <benchmark/benchmark.h>

#include <chrono>
#include <memory>
#include <vector>

#include "app/command_script.hpp"
#include "app/sim_session.hpp"
#include "app/trial_runner.hpp"
#include "config/load.hpp"

namespace {

using namespace stance;

const config::Profile& s1() {
  static const config::Profile p = config::load_profile_by_name("S1");
  return p;
}

states::Command cmd(const char* text) { return *states::parse_command(text).command; }

// A session standing in closed loop, ready to be ticked.
std::unique_ptr<app::SimSession> standing_session() {
  sim::SimOptions so;
  so.seed = 1;
  auto s = std::make_unique<app::SimSession>(s1(), so, app::LoopOptions{});
  s->step(cmd("stand"));
  for (int i = 0; i < 600; ++i) s->step(std::nullopt);
  return s;
}

// The control tick alone (drivers read, CoP, supervisor, controller, interlock, write),
// without advancing the simulated subject: what the software adds per tick.
void BM_ControlTick(benchmark::State& state) {
  auto s = standing_session();
  app::ControlLoop& loop = s->loop();
  Nanos t = s->next_time();
  for (auto _ : state) {
    t += from_ms(10);
    benchmark::DoNotOptimize(loop.tick(t, std::nullopt));
  }
}
BENCHMARK(BM_ControlTick);

// One tick including the 10 physics steps of the simulated subject behind it.
void BM_SimulatedTick(benchmark::State& state) {
  auto s = standing_session();
  for (auto _ : state) benchmark::DoNotOptimize(s->step(std::nullopt));
}
BENCHMARK(BM_SimulatedTick);

// Sensor sample in -> stimulator command out: wall time from the start of tick() (the
// drivers' read) to the return after the stimulator write, measured per tick.
void BM_SensorToStimulatorLatency(benchmark::State& state) {
  auto s = standing_session();
  app::ControlLoop& loop = s->loop();
  Nanos t = s->next_time();
  for (auto _ : state) {
    t += from_ms(10);
    const auto a = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(loop.tick(t, std::nullopt));
    const auto b = std::chrono::steady_clock::now();
    state.SetIterationTime(std::chrono::duration<double>(b - a).count());
  }
}
BENCHMARK(BM_SensorToStimulatorLatency)->UseManualTime();

// A 60 s session in lock-step: stand, quiet standing, pulls.
void BM_Session60s(benchmark::State& state) {
  const auto script = app::builtin_session(s1(), 1);
  for (auto _ : state) {
    sim::SimOptions so;
    so.seed = 1;
    app::SimSession s(s1(), so, app::LoopOptions{});
    std::size_t next = 0;
    while (s.next_time() <= from_seconds(60.0)) {
      std::optional<states::Command> c;
      if (next < script.size() && script[next].t <= s.next_time()) c = script[next++].command;
      benchmark::DoNotOptimize(s.step(c));
    }
  }
  state.counters["realtime_factor"] =
      benchmark::Counter(60.0 * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Session60s)->Unit(benchmark::kMillisecond);

// Makes the simulated session of one trial, as `stance trial` does.
std::unique_ptr<app::Session> trial_session(protocol::Condition c, std::uint64_t seed) {
  sim::SimOptions so;
  so.seed = seed;
  app::LoopOptions lo;
  lo.stimulation = c == protocol::Condition::feedback ? app::StimulationMode::feedback
                                                      : app::StimulationMode::baseline;
  return std::make_unique<app::SimSession>(s1(), so, lo);
}

void report_simulated(benchmark::State& state, double simulated_s) {
  state.counters["simulated_s"] = simulated_s;
  state.counters["realtime_factor"] = benchmark::Counter(
      simulated_s * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

// The whole protocol of seed 001 (4 postures x 2 conditions x 3 trials x 12 pulls).
void BM_WholeTrial(benchmark::State& state) {
  double simulated_s = 0.0;
  for (auto _ : state) {
    const protocol::ProtocolPlan plan = protocol::make_plan(s1().pulls, 1);
    const app::ProtocolResult r = app::run_protocol(s1(), plan, trial_session);
    simulated_s = r.simulated_s;
    benchmark::DoNotOptimize(r);
  }
  report_simulated(state, simulated_s);
}
BENCHMARK(BM_WholeTrial)->Unit(benchmark::kSecond)->Iterations(1);

// One evaluation of a tuning problem's evaluation set (issue 12 §5): the feedback half of
// seed 001's protocol, 4 postures x 3 trials x 12 pulls under CoP feedback (about 865
// simulated s). The target is at most 2 s on one core.
void BM_FeedbackHalfProtocolS1(benchmark::State& state) {
  protocol::ProtocolPlan plan = protocol::make_plan(s1().pulls, 1);
  std::erase_if(plan.trials, [](const protocol::PlannedTrial& t) {
    return t.condition != protocol::Condition::feedback;
  });
  double simulated_s = 0.0;
  for (auto _ : state) {
    const app::ProtocolResult r = app::run_protocol(s1(), plan, trial_session);
    simulated_s = r.simulated_s;
    benchmark::DoNotOptimize(r);
  }
  report_simulated(state, simulated_s);
  state.counters["evaluations_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_FeedbackHalfProtocolS1)->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
