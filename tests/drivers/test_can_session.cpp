// A whole standing session over the in-process CAN bus (CAN drivers + device simulators in
// lock-step, app::CanSession) against the same session over the in-process simulated drivers
// (app::SimSession): same seed, same script, the same outcome within noise. Noise differs by
// design: the sensor node also samples the joints, which draws from the subject's sensor noise
// stream, and the bus quantizes (0.1 N, 0.01 N*m, 0.1 mA, 0.1 % of the actuator's rated force).
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <deque>

#include "app/can_session.hpp"
#include "app/command_script.hpp"
#include "app/session_summary.hpp"
#include "app/sim_session.hpp"
#include "config/load.hpp"
#include "drivers/socketcan/bus_load.hpp"
#include "drivers/socketcan/protocol_decoder.hpp"
#include "sim/can_devices/fault_schedule.hpp"
#include "sim/can_devices/in_process_rig.hpp"
#include "sim/fault_injection/subject_engine_fault.hpp"

namespace stance::app {
namespace {

struct Outcome {
  SessionSummary summary;
  bool fell = false;
  std::string fall_reason;
  std::vector<TickRecord> ticks;
  double seconds_per_tick = 0.0;
};

Outcome run(Session& session, const std::vector<TimedCommand>& script, double length_s) {
  Outcome out;
  SummaryBuilder b;
  std::deque<TimedCommand> pending(script.begin(), script.end());
  const Nanos end = from_seconds(length_s);
  const auto wall = std::chrono::steady_clock::now();
  std::size_t n = 0;
  for (Nanos t = session.next_time(); t <= end; t = session.next_time()) {
    std::optional<states::Command> cmd;
    if (!pending.empty() && pending.front().t <= t) {
      cmd = pending.front().command;
      pending.pop_front();
    }
    const TickRecord& r = session.step(cmd);
    b.add(r);
    out.ticks.push_back(r);
    ++n;
  }
  out.seconds_per_tick =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall).count() / static_cast<double>(n);
  out.summary = b.finish();
  return out;
}

const config::Profile& s1() {
  static const config::Profile p = config::load_profile_by_name("S1");
  return p;
}

double peak_pull(const Outcome& o) {
  double m = 0.0;
  for (const TickRecord& r : o.ticks) m = std::max(m, r.pull_n);
  return m;
}

TEST(CanSession, FullSessionOverCanMatchesTheSimulatedDrivers) {
  const std::uint64_t seed = 4;
  const std::vector<TimedCommand> script = builtin_session(s1(), seed);
  const double length = builtin_session_length_s(s1());
  LoopOptions loop;
  loop.stimulation = StimulationMode::feedback;
  sim::SimOptions sim_options;
  sim_options.seed = seed;

  SimSession sim_session(s1(), sim_options, loop);
  Outcome in_process = run(sim_session, script, length);
  in_process.fell = sim_session.world().truth().fallen;

  sim::can_devices::InProcessRig rig(s1(), sim_options, can::layout_for(s1()));
  std::uint64_t frames = 0, bad = 0;
  std::string first_bad;
  const can::NetworkLayout layout = can::layout_for(s1());
  can::DecodeSummary traffic;
  rig.network().set_tap([&](const can::CanFrame& f) {
    ++frames;
    const can::FrameReport r = can::describe_frame(f, layout);
    traffic.add(f, r);
    if (!r.documented && bad++ == 0) first_bad = r.kind + ": " + r.text;
  });
  CanSessionOptions options;
  options.lockstep = [&rig](Nanos t) { rig.run_until(t); };
  CanSession can_session(s1(), rig.controller_bus(), loop, options);
  EXPECT_EQ(can_session.next_time(), 0) << "bring-up takes no virtual time in lock-step";
  EXPECT_TRUE(can_session.real_drivers()) << "sim fault injection must be refused over CAN";
  EXPECT_FALSE(sim_session.real_drivers());
  Outcome over_can = run(can_session, script, length);
  over_can.fell = rig.world().truth().fallen;
  over_can.fall_reason = rig.world().truth().fall_reason;

  // Stayed upright through the same 12 pulls, back in the chair at the end.
  EXPECT_FALSE(in_process.fell);
  EXPECT_FALSE(over_can.fell) << over_can.fall_reason;
  EXPECT_EQ(over_can.summary.pulls, in_process.summary.pulls);
  EXPECT_EQ(over_can.summary.pulls, 12u);
  EXPECT_EQ(over_can.summary.final_state, in_process.summary.final_state);
  EXPECT_EQ(over_can.summary.final_state, "sit");
  // Quiet standing sway and pull responses alike within noise.
  const double rms_ratio = over_can.summary.cop_rms_mm / in_process.summary.cop_rms_mm;
  EXPECT_GT(rms_ratio, 0.67) << over_can.summary.cop_rms_mm << " vs " << in_process.summary.cop_rms_mm;
  EXPECT_LT(rms_ratio, 1.5) << over_can.summary.cop_rms_mm << " vs " << in_process.summary.cop_rms_mm;
  const double peak_ratio = over_can.summary.peak_cop_mm / in_process.summary.peak_cop_mm;
  EXPECT_GT(peak_ratio, 0.8);
  EXPECT_LT(peak_ratio, 1.25);
  const double walker_ratio = over_can.summary.peak_walker_n / in_process.summary.peak_walker_n;
  EXPECT_GT(walker_ratio, 0.8);
  EXPECT_LT(walker_ratio, 1.25);
  EXPECT_NEAR(peak_pull(over_can), peak_pull(in_process), 0.11) << "0.1 N force resolution";

  // Every frame on the bus is documented and well-formed; nothing was rejected.
  EXPECT_GT(frames, 100000u);
  EXPECT_EQ(bad, 0u) << first_bad;
  EXPECT_EQ(can_session.master().endpoint().errors().total(), 0u);
  EXPECT_EQ(rig.devices().endpoint().errors().total(), 0u);
  // Bus load of the real traffic stays under the computed worst case.
  const double computed = can::protocol_bus_load(layout, s1().control.rate_hz).bits_per_s;
  EXPECT_LT(traffic.bits_per_s(), computed);
  EXPECT_GT(traffic.bits_per_s(), 0.8 * computed);
  std::printf("sim drivers: CoP RMS %.2f mm, peak %.1f mm, walker peak %.1f N, %.1f us/tick\n",
              in_process.summary.cop_rms_mm, in_process.summary.peak_cop_mm,
              in_process.summary.peak_walker_n, in_process.seconds_per_tick * 1e6);
  std::printf("CAN drivers: CoP RMS %.2f mm, peak %.1f mm, walker peak %.1f N, %.1f us/tick, "
              "%llu frames, worst-case %.1f kbit/s (computed %.1f)\n",
              over_can.summary.cop_rms_mm, over_can.summary.peak_cop_mm, over_can.summary.peak_walker_n,
              over_can.seconds_per_tick * 1e6, static_cast<unsigned long long>(frames),
              traffic.bits_per_s() / 1000.0, computed / 1000.0);
}

// A 1 s bus-off while the subject stands: the controller cannot send, so the stimulator's
// keep-alive trips (100 ms) and holds its baseline. When the bus is back the supervisor is in
// fault, hold_baseline, and the controller takes the stimulator over at the held output
// (docs/can_protocol.md, "Taking over after a hold"): the subject stays up until the
// operator's `sit` (8 s after the bus-off, past the 5 s hold and 3 s ramp it would otherwise
// have run) and is seated at the end; stimulation is never switched off.
TEST(CanSession, BusOffWhileStandingTheStimulatorIsTakenOverAndTheSubjectStaysUp) {
  sim::SimOptions sim_options;
  sim_options.seed = 5;
  sim::can_devices::InProcessRig rig(s1(), sim_options, can::layout_for(s1()));
  CanSessionOptions options;
  options.lockstep = [&rig](Nanos t) { rig.run_until(t); };
  CanSession session(s1(), rig.controller_bus(), LoopOptions{}, options);
  const std::vector<TimedCommand> script = parse_command_script("1 stand\n19.5 sit\n", "test");
  sim::can_devices::FaultSchedule faults({sim::can_devices::parse_fault("bus-off@10"),
                                          sim::can_devices::parse_fault("restart@11")});
  std::deque<TimedCommand> pending(script.begin(), script.end());
  bool saw_hold_baseline_fault = false, stim_off = false, held = false;
  for (Nanos t = session.next_time(); t <= from_seconds(24.0); t = session.next_time()) {
    faults.apply_due(t, rig.devices(), rig.device_bus());
    std::optional<states::Command> cmd;
    if (!pending.empty() && pending.front().t <= t) {
      cmd = pending.front().command;
      pending.pop_front();
    }
    const TickRecord& r = session.step(cmd);
    if (r.state == states::State::fault && r.action == safety::FaultAction::hold_baseline) {
      saw_hold_baseline_fault = true;
    }
    if (r.action == safety::FaultAction::stim_off) stim_off = true;
    if (rig.devices().stimulator().keepalive().mode() == can::stim::StimMode::keepalive_hold) held = true;
  }
  EXPECT_TRUE(faults.done());
  EXPECT_TRUE(held) << "the bus-off must have tripped the keep-alive, or this test tests nothing";
  EXPECT_EQ(session.drivers().stimulator->keepalive_takeovers(), 1u);
  EXPECT_EQ(rig.devices().stimulator().keepalive().mode(), can::stim::StimMode::normal);
  EXPECT_TRUE(saw_hold_baseline_fault);
  EXPECT_FALSE(stim_off);
  EXPECT_FALSE(rig.world().truth().fallen) << rig.world().truth().fall_reason;
  EXPECT_EQ(rig.world().truth().phase, sim::SubjectPhase::seated) << "back in the chair";
}

// Rung 2 behind the same CAN devices (issue 13 "Selection"): the rig builds the subject
// SimOptions::model names, and S1 stands on the 3-D subject over CAN as in-process. Then the
// subject's engine is corrupted: the sensor node stops sampling (a subject with no readings to
// trust), and the controller's fault policy holds the baseline for the stale sensors, as it
// does with the in-process simulated drivers (tests/scenarios/test_subject_engine_fault.cpp).
TEST(CanSession, TheThreeDSubjectStandsOverCanAndItsEngineFaultSilencesTheSensors) {
  sim::SimOptions sim_options;
  sim_options.seed = 3;
  sim_options.model = sim::SubjectModel::three_d;
  sim::can_devices::InProcessRig rig(s1(), sim_options, can::layout_for(s1()));
  ASSERT_EQ(rig.world().model(), sim::SubjectModel::three_d);
  CanSessionOptions options;
  options.lockstep = [&rig](Nanos t) { rig.run_until(t); };
  CanSession session(s1(), rig.controller_bus(), LoopOptions{}, options);
  const std::vector<TimedCommand> script = parse_command_script("1 stand\n", "test");
  std::deque<TimedCommand> pending(script.begin(), script.end());
  const Nanos corrupt_at = from_seconds(6.0);
  bool corrupted = false;
  std::uint64_t samples_at_corruption = 0;
  std::optional<Nanos> fault_at;
  safety::FaultAction action_at_end = safety::FaultAction::none;
  for (Nanos t = session.next_time(); t <= from_seconds(7.0); t = session.next_time()) {
    if (!corrupted && t > corrupt_at) {
      ASSERT_FALSE(rig.world().truth().fallen) << rig.world().truth().fall_reason;
      ASSERT_EQ(session.loop().decision().state, states::State::stand);
      sim::faults::FaultSpec nan;
      nan.target = *sim::faults::parse_target("subject_engine").target;
      nan.mode = sim::faults::Mode::nan;
      sim::faults::corrupt_engine_state(nan, rig.world());
      samples_at_corruption = rig.devices().sensors().samples_sent();
      corrupted = true;
    }
    std::optional<states::Command> cmd;
    if (!pending.empty() && pending.front().t <= t) {
      cmd = pending.front().command;
      pending.pop_front();
    }
    const TickRecord& r = session.step(cmd);
    if (r.state == states::State::fault && !fault_at) fault_at = t;
    action_at_end = r.action;
  }
  ASSERT_TRUE(corrupted);
  ASSERT_TRUE(rig.world().engine_fault());
  EXPECT_NE(rig.world().engine_fault()->find("MuJoCo"), std::string::npos);
  // At most the sample of the SYNC already under way when the engine failed.
  EXPECT_LE(rig.devices().sensors().samples_sent(), samples_at_corruption + 1);
  ASSERT_TRUE(fault_at);
  EXPECT_GE(*fault_at, corrupt_at);
  EXPECT_LE(*fault_at, corrupt_at + from_ms(150)) << "100 ms staleness timeout";
  EXPECT_EQ(action_at_end, safety::FaultAction::hold_baseline);
  EXPECT_TRUE(session.loop().safety().flags().flags[static_cast<std::size_t>(
                  safety::FlagId::force_plate_left_stale)].raised);
}

TEST(CanSession, RefusesAProfileTheBusCannotCarry) {
  config::Profile fast = s1();
  fast.control.rate_hz = 250.0;
  sim::SimOptions sim_options;
  sim::can_devices::InProcessRig rig(fast, sim_options, can::layout_for(fast));
  CanSessionOptions options;
  options.lockstep = [&rig](Nanos t) { rig.run_until(t); };
  try {
    CanSession s(fast, rig.controller_bus(), LoopOptions{}, options);
    FAIL() << "a 250 Hz session with 22 channels must be refused";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("over the 50 % limit"), std::string::npos) << e.what();
  }
}

TEST(CanSession, MissingDeviceIsNamedAtBringUp) {
  sim::SimOptions sim_options;
  sim::can_devices::InProcessRig rig(s1(), sim_options, can::layout_for(s1()));
  rig.devices().drive(PullDirection::ba).set_silent(true);
  CanSessionOptions options;
  options.lockstep = [&rig](Nanos t) { rig.run_until(t); };
  try {
    CanSession s(s1(), rig.controller_bus(), LoopOptions{}, options);
    FAIL() << "bring-up must fail without the BA actuator";
  } catch (const std::runtime_error& e) {
    // Powered up (its boot-up heartbeat came), then silent: the first SDO names it.
    const std::string what = e.what();
    EXPECT_NE(what.find("actuator BA (node 0x22)"), std::string::npos) << what;
    EXPECT_NE(what.find("no response from node 0x22"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace stance::app

namespace stance::app {
namespace {

// Paced bring-up ends with one SYNC answered by every sensor: a sensor node that is up (its
// heartbeat comes) but sends no sample fails bring-up, naming what is missing, instead of
// faulting the first control tick as stale.
TEST(CanSessionPaced, SensorNodeWithoutSamplesIsNamedAtBringUp) {
  sim::SimOptions sim_options;
  sim::can_devices::InProcessRig rig(s1(), sim_options, can::layout_for(s1()), {},
                                     sim::can_devices::RigClock::monotonic);
  rig.devices().sensors().set_sampling(false);
  try {
    CanSession s(s1(), rig.controller_bus(), LoopOptions{}, CanSessionOptions{});
    FAIL() << "bring-up must fail when no sensor sample comes";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("no sample within 1000 ms of the first SYNC from: force "
                                         "plates walker joint angles"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace stance::app

namespace stance::app {
namespace {

// The paced path of CanSession (what `stance run --drivers can` runs), in-process on the
// monotonic clock: 1.5 s of real time, standing up. The devices run whenever the controller
// waits for its sample, as they would in their own boxes.
TEST(CanSessionPaced, TicksOnTheBusClockWithASamplePerTick) {
  sim::SimOptions sim_options;
  sim_options.seed = 2;
  sim::can_devices::InProcessRig rig(s1(), sim_options, can::layout_for(s1()), {},
                                     sim::can_devices::RigClock::monotonic);
  CanSession session(s1(), rig.controller_bus(), LoopOptions{}, CanSessionOptions{});
  const Nanos start = session.next_time();
  EXPECT_EQ(start % from_ms(10), 0) << "ticks sit on period boundaries of the bus clock";
  states::Command stand;
  stand.kind = states::Command::Kind::stand;
  can::CanSensorNode::SampleMark last;
  std::uint32_t whole_answers = 0;
  int n = 0;
  for (; session.next_time() < start + from_seconds(1.5); ++n) {
    const TickRecord& r = session.step(n == 10 ? std::optional<states::Command>(stand) : std::nullopt);
    EXPECT_GE(rig.controller_bus().now(), r.t) << "a tick never runs before its time";
    // The tick saw a new plates, walker and joint sample: the whole answer to its SYNC.
    if (session.drivers().sensor_node->answered_since(last)) ++whole_answers;
    last = session.drivers().sensor_node->mark();
  }
  // 1.5 s of 10 ms periods: each one either ticked or was skipped because the session fell
  // more than a period behind the bus clock (a busy machine), never both, never neither.
  EXPECT_EQ(static_cast<std::uint64_t>(n) + session.skipped_ticks(), 150u);
  EXPECT_GE(whole_answers + session.skipped_ticks(), 140u) << "every sensor's sample of each tick's SYNC (late ticks excepted)";
  EXPECT_EQ(session.loop().decision().state, states::State::stand);
  EXPECT_EQ(rig.devices().stimulator().keepalive().mode(), can::stim::StimMode::normal);
  EXPECT_EQ(session.master().endpoint().errors().total(), 0u);
  EXPECT_EQ(rig.devices().room().rises(), 1u) << "the staff helped the subject up";
}

}  // namespace
}  // namespace stance::app
