// Cost of telemetry on the control thread (numbers go in the closing notes, never into timed
// assertions): one control tick (ControlLoop::tick) plus TelemetryPublisher::offer, with 0 and
// with 4 stance-monitor processes attached, and offer() alone.
// Run it in a namespace of its own so that its DDS traffic stays off the network:
//   scripts/netns-run build/bench/bench_telemetry
// (it uses domain 77 and the builtin transports; the monitors are separate processes, as a
// real monitor is).
#include <benchmark/benchmark.h>

#include <chrono>
#include <memory>
#include <thread>

#include "app/sim_session.hpp"
#include "config/load.hpp"
#include "telemetry/telemetry_publisher.hpp"
#include "tests/telemetry/process.hpp"

namespace {

using namespace stance;
constexpr int kDomain = 77;

const config::Profile& s1() {
  static const config::Profile p = config::load_profile_by_name("S1");
  return p;
}

telemetry::TelemetryConfig bench_config() {
  telemetry::TelemetryConfig c;
  c.participant.domain_id = kDomain;
  c.participant.name = "bench-telemetry";
  return c;
}

std::unique_ptr<app::SimSession> standing_session() {
  auto s = std::make_unique<app::SimSession>(s1(), sim::SimOptions{}, app::LoopOptions{});
  s->step(*states::parse_command("stand").command);
  for (int i = 0; i < 600; ++i) s->step(std::nullopt);
  return s;
}

// N stance-monitor processes subscribed to everything, until the benchmark ends.
std::vector<std::unique_ptr<test::Process>> start_monitors(int n, telemetry::TelemetryPublisher& pub) {
  std::vector<std::unique_ptr<test::Process>> monitors;
  for (int i = 0; i < n; ++i) {
    monitors.push_back(std::make_unique<test::Process>(
        std::vector<std::string>{STANCE_MONITOR, "--domain", std::to_string(kDomain), "--quiet"},
        std::string("/tmp/bench_telemetry_monitor_") + std::to_string(i)));
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (pub.telemetry_readers() < n && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return monitors;
}

void report(benchmark::State& state, const telemetry::PublisherStats& s, int readers) {
  state.counters["monitors_matched"] = readers;
  state.counters["dropped_pct"] =
      s.offered ? 100.0 * static_cast<double>(s.dropped) / static_cast<double>(s.offered) : 0.0;
}

// Unpaced: ticks as fast as the loop runs (far above any real rate), so the publisher thread
// is saturated and competes for the cores; drops are expected and reported.
void BM_TickAndOffer(benchmark::State& state) {
  const int monitors = static_cast<int>(state.range(0));
  auto session = standing_session();
  app::ControlLoop& loop = session->loop();
  telemetry::TelemetryPublisher pub(bench_config(), s1());
  auto procs = start_monitors(monitors, pub);
  const int readers = pub.telemetry_readers();
  Nanos t = session->next_time();
  for (auto _ : state) {
    t += from_ms(10);
    const app::TickRecord& rec = loop.tick(t, std::nullopt);
    pub.offer(rec, loop.decision(), loop.events());
    benchmark::DoNotOptimize(rec);
  }
  report(state, pub.shutdown(), readers);
}
BENCHMARK(BM_TickAndOffer)->Arg(0)->Arg(4)->ArgName("monitors");

// Paced at 1 kHz, as `stance run --paced` with rate_hz = 1000: the wall time of tick + offer
// per tick, the number the control thread actually pays.
void BM_TickAndOfferPaced1kHz(benchmark::State& state) {
  const int monitors = static_cast<int>(state.range(0));
  auto session = standing_session();
  app::ControlLoop& loop = session->loop();
  telemetry::TelemetryPublisher pub(bench_config(), s1());
  auto procs = start_monitors(monitors, pub);
  const int readers = pub.telemetry_readers();
  Nanos t = session->next_time();
  auto next = std::chrono::steady_clock::now();
  for (auto _ : state) {
    next += std::chrono::milliseconds(1);
    std::this_thread::sleep_until(next);
    t += from_ms(1);
    const auto a = std::chrono::steady_clock::now();
    const app::TickRecord& rec = loop.tick(t, std::nullopt);
    pub.offer(rec, loop.decision(), loop.events());
    const auto b = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(rec);
    state.SetIterationTime(std::chrono::duration<double>(b - a).count());
  }
  report(state, pub.shutdown(), readers);
}
BENCHMARK(BM_TickAndOfferPaced1kHz)->Arg(0)->Arg(4)->ArgName("monitors")->UseManualTime()
    ->Iterations(5000);

// The tick alone, paced the same way: the baseline the two above add offer() to.
void BM_TickOnlyPaced1kHz(benchmark::State& state) {
  auto session = standing_session();
  app::ControlLoop& loop = session->loop();
  Nanos t = session->next_time();
  auto next = std::chrono::steady_clock::now();
  for (auto _ : state) {
    next += std::chrono::milliseconds(1);
    std::this_thread::sleep_until(next);
    t += from_ms(1);
    const auto a = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(loop.tick(t, std::nullopt));
    const auto b = std::chrono::steady_clock::now();
    state.SetIterationTime(std::chrono::duration<double>(b - a).count());
  }
}
BENCHMARK(BM_TickOnlyPaced1kHz)->UseManualTime()->Iterations(5000);

// offer() alone with a synthetic record, paced at 1 kHz so the ring never fills.
void BM_OfferOnlyPaced1kHz(benchmark::State& state) {
  telemetry::TelemetryPublisher pub(bench_config(), s1());
  app::TickRecord rec;
  rec.applied_pw_us.assign(s1().muscles.size(), 100);
  states::Decision d;
  auto next = std::chrono::steady_clock::now();
  for (auto _ : state) {
    next += std::chrono::milliseconds(1);
    std::this_thread::sleep_until(next);
    rec.t += from_ms(1);
    ++rec.tick;
    const auto a = std::chrono::steady_clock::now();
    pub.offer(rec, d, {});
    const auto b = std::chrono::steady_clock::now();
    state.SetIterationTime(std::chrono::duration<double>(b - a).count());
  }
  report(state, pub.shutdown(), 0);
}
BENCHMARK(BM_OfferOnlyPaced1kHz)->UseManualTime()->Iterations(5000);

}  // namespace

BENCHMARK_MAIN();
