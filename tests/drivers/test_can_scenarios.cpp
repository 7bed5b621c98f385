// The CAN drivers against the simulated devices, through a Bench (can_bench.hpp): built as
// test_can_scenarios over the in-process bus, and as test_can_scenarios_vcan over SocketCAN
// vcan0 in the VM. Time moves by the bench; every wait is bounded.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <optional>

#include "can_bench.hpp"
#include "config/load.hpp"
#include "drivers/socketcan/can_driver_set.hpp"
#include "drivers/socketcan/candump_format.hpp"
#include "safety/interlock.hpp"

namespace stance::can::testing {
namespace {

using drivers::IoResult;
using sim::can_devices::DeviceSimulators;

class CanScenario : public ::testing::Test {
 protected:
  void SetUp() override {
    profile_ = config::load_profile_by_name("S1");
    layout_ = layout_for(profile_);
    layout_.keepalive_hold = from_ms(400);  // short, so the real-time run stays short
    layout_.keepalive_ramp = from_ms(400);
    std::string why;
    bench_ = make_bench(profile_, layout_, 7, why);
    if (!bench_) {
      const char* require = std::getenv("STANCE_REQUIRE_VCAN");
      if (require != nullptr && std::string(require) == "1") FAIL() << why;
      GTEST_SKIP() << why;
    }
    master_ = std::make_unique<CanMaster>(bench_->controller_bus(), layout_);
    drivers_ = make_can_drivers(*master_, profile_);
    interlock_ = std::make_unique<safety::Interlock>(profile_);
    std::string error;
    ASSERT_EQ(drivers_->bring_up(error), IoResult::ok) << error;
    t_ = bench_->now();
  }

  // One control period: time moves on, SYNC, the devices answer.
  void tick() {
    t_ += from_ms(10);
    bench_->advance_to(t_);
    const CanSensorNode::SampleMark before = drivers_->sensor_node->mark();
    master_->send_sync();
    bench_->settle();
    master_->service();
    if (bench_->real_time()) {
      // On vcan the devices answer from their own thread, and under emulation not always
      // within settle()'s 3 ms: wait (bounded) for this SYNC's samples, as CanSession does,
      // so that each tick sees its own answer (a silent sensor node just costs the bound).
      drivers_->sensor_node->await_samples_after(before, from_ms(100));
    }
  }
  void ticks(int n) {
    for (int i = 0; i < n; ++i) tick();
  }
  // Every muscle at `pw_us` through the interlock (open loop).
  safety::SafeStimCommand command(double pw_us) {
    const std::vector<double> request(profile_.muscles.size(), pw_us);
    safety::InterlockContext ctx;
    ctx.now = t_;
    return interlock_->apply(request, ctx);
  }
  void write_pw(double pw_us) {
    ASSERT_EQ(drivers_->set.stimulator->write(command(pw_us)), IoResult::ok)
        << drivers_->set.stimulator->last_error();
  }
  // Sends every muscle at `pw_us`, through an interlock of its own, as the keep-alive
  // baseline (as CanSession does for the posture's baseline) and returns it.
  safety::SafeStimCommand send_keepalive_baseline(double pw_us) {
    const std::vector<double> base(profile_.muscles.size(), pw_us);
    safety::Interlock baseline_interlock(profile_);
    safety::InterlockContext ctx;
    std::optional<safety::SafeStimCommand> b;
    for (int i = 10; i >= 0; --i) {  // from zero, within its slew limit
      ctx.now = t_ - from_ms(10) * i;
      b = baseline_interlock.apply(base, ctx);
    }
    EXPECT_EQ(drivers_->stimulator->write_keepalive_baseline(*b), IoResult::ok);
    return *b;
  }
  stim::StimMode device_mode() {
    stim::StimMode m{};
    bench_->with_devices([&](DeviceSimulators& d) { m = d.stimulator().keepalive().mode(); });
    return m;
  }
  int device_output(int channel) {
    int pw = -1;
    bench_->with_devices([&](DeviceSimulators& d) {
      pw = d.stimulator().output()[static_cast<std::size_t>(channel - 1)].pw_us;
    });
    return pw;
  }
  std::size_t index_of(const std::string& muscle) const {
    for (std::size_t i = 0; i < profile_.muscles.size(); ++i) {
      if (profile_.muscles[i].name == muscle) return i;
    }
    return profile_.muscles.size();
  }

  config::Profile profile_;
  NetworkLayout layout_;
  std::unique_ptr<Bench> bench_;
  std::unique_ptr<CanMaster> master_;
  std::unique_ptr<CanDrivers> drivers_;
  std::unique_ptr<safety::Interlock> interlock_;
  Nanos t_ = 0;
};

TEST_F(CanScenario, StimulationReachesTheSubjectAndIsReadBack) {
  tick();
  for (int i = 0; i < 4; ++i) {  // the interlock's slew limit takes a few ticks to 40 us
    write_pw(40.0);
    tick();
  }
  const int channel = profile_.muscles[0].channel;
  EXPECT_EQ(device_output(channel), 40);
  StimulatorStatus st;
  ASSERT_EQ(drivers_->set.stimulator->read(st), IoResult::ok) << drivers_->set.stimulator->last_error();
  ASSERT_EQ(st.channels.size(), profile_.muscles.size());
  EXPECT_EQ(st.channels[0].channel, channel);
  EXPECT_EQ(st.channels[0].applied_pw_us, 40);
  EXPECT_NEAR(st.channels[0].applied_amplitude_ma, profile_.muscles[0].amplitude_ma, 0.05);
  EXPECT_FALSE(st.device_error);
  EXPECT_EQ(drivers_->stimulator->mode(), stim::StimMode::normal);
}

// The readback and the command sequence it is checked against must come from one SYNC's
// answer: a state frame that closes a set with a group missing (a controller reading while the
// answer is still arriving, or a lost frame) leaves the last complete readback in place.
TEST_F(CanScenario, ReadbackIsTakenOnlyFromACompleteStatusSet) {
  tick();
  for (int i = 0; i < 4; ++i) {
    write_pw(40.0);
    tick();
  }
  StimulatorStatus before;
  ASSERT_EQ(drivers_->set.stimulator->read(before), IoResult::ok);
  ASSERT_EQ(before.channels[0].applied_pw_us, 40);
  const int groups = stim::groups_for(layout_.stim_channels);
  // What the device would answer, with every channel's PW changed to 99 us.
  std::vector<stim::StatusFrame> answer(static_cast<std::size_t>(groups));
  bench_->with_devices([&](DeviceSimulators& d) {
    for (int g = 0; g < groups; ++g) {
      stim::StatusFrame& sf = answer[static_cast<std::size_t>(g)];
      sf.group = g;
      for (int k = 0; k < stim::kChannelsPerFrame; ++k) {
        const std::size_t i = static_cast<std::size_t>(g * stim::kChannelsPerFrame + k);
        if (i >= d.stimulator().output().size()) break;
        sf.channel[static_cast<std::size_t>(k)].pw_us = 99;
        sf.channel[static_cast<std::size_t>(k)].amplitude_da = d.stimulator().output()[i].amplitude_da;
      }
    }
  });
  stim::StateFrame state;
  state.mode = stim::StimMode::normal;
  state.last_sequence = 9;
  // Group 0 only, then the state frame: incomplete, dropped.
  bench_->send_foreign(stim::encode_status(layout_, answer[0]));
  bench_->send_foreign(stim::encode_state(layout_, state));
  bench_->settle();
  master_->service();
  StimulatorStatus torn;
  drivers_->set.stimulator->read(torn);
  EXPECT_EQ(torn.channels[0].applied_pw_us, 40) << "a torn set must not replace the readback";
  EXPECT_EQ(torn.stamp, before.stamp);
  EXPECT_EQ(torn.readback_age, before.readback_age) << "nor its command sequence";
  EXPECT_EQ(drivers_->stimulator->incomplete_status_sets(), 1u);
  // Every group, then the state frame: committed, values and sequence together.
  t_ += from_ms(1);
  bench_->advance_to(t_);
  for (const stim::StatusFrame& sf : answer) bench_->send_foreign(stim::encode_status(layout_, sf));
  bench_->send_foreign(stim::encode_state(layout_, state));
  bench_->settle();
  master_->service();
  StimulatorStatus whole;
  drivers_->set.stimulator->read(whole);
  EXPECT_EQ(whole.channels[0].applied_pw_us, 99);
  EXPECT_GT(whole.stamp, before.stamp);
  EXPECT_NE(whole.readback_age, before.readback_age);
  EXPECT_EQ(drivers_->stimulator->incomplete_status_sets(), 1u);
}

TEST_F(CanScenario, SensorSamplesFollowTheSubject) {
  ticks(3);
  ForcePlateSample p;
  ASSERT_EQ(drivers_->set.force_plates->read(p), IoResult::ok) << drivers_->set.force_plates->last_error();
  WalkerSample w;
  ASSERT_EQ(drivers_->set.walker->read(w), IoResult::ok);
  JointSample j;
  ASSERT_EQ(drivers_->set.joints->read(j), IoResult::ok);
  EXPECT_GE(p.left.sequence, 2u);
  EXPECT_EQ(w.sequence, p.left.sequence);
  double truth_fz = 0.0;
  bench_->with_devices([&](DeviceSimulators& d) { truth_fz = d.world().truth().plates_fz_n; });
  // Seated: the feet carry part of the weight; plate noise is ~1.5 N per plate.
  EXPECT_NEAR(p.left.wrench.fz + p.right.wrench.fz, truth_fz, 10.0);
  EXPECT_GT(p.left.wrench.fz, 0.0);
  const std::uint32_t seq = p.left.sequence;
  tick();
  drivers_->set.force_plates->read(p);
  EXPECT_EQ(p.left.sequence, seq + 1) << "one new sample per SYNC";
}

TEST_F(CanScenario, PullPlaysTheTrapezoidInProfileTorqueMode) {
  tick();
  const PullProfile pull{PullDirection::fo, 20.2, {}};
  ASSERT_EQ(drivers_->set.actuator->play(pull), IoResult::ok) << drivers_->set.actuator->last_error();
  double peak = 0.0;
  bool busy_seen = false;
  ActuatorStatus s;
  for (int i = 0; i < 90; ++i) {
    tick();
    ASSERT_EQ(drivers_->set.actuator->read(s), IoResult::ok) << drivers_->set.actuator->last_error();
    busy_seen = busy_seen || s.busy;
    peak = std::max(peak, s.force_n);
  }
  EXPECT_TRUE(busy_seen);
  EXPECT_FALSE(s.busy) << "done 700 ms after onset";
  EXPECT_NEAR(peak, 20.2, 0.15);
  bench_->with_devices([&](DeviceSimulators& d) {
    EXPECT_EQ(d.drive(PullDirection::fo).pulls_started(), 1u);
    EXPECT_EQ(d.drive(PullDirection::fo).torque_actual(), 0);
    EXPECT_EQ(d.drive(PullDirection::ba).pulls_started(), 0u);
  });
  EXPECT_EQ(drivers_->set.actuator->play(pull), IoResult::ok) << "ready for the next pull";
}

TEST_F(CanScenario, LostStimulatorHeartbeatIsDetected) {
  ticks(2);
  write_pw(0.0);
  StimulatorStatus st;
  ASSERT_EQ(drivers_->set.stimulator->read(st), IoResult::ok);
  bench_->with_devices([](DeviceSimulators& d) { d.stimulator().set_heartbeat_enabled(false); });
  for (int i = 0; i < 45; ++i) {
    write_pw(0.0);
    tick();
  }
  EXPECT_EQ(drivers_->set.stimulator->read(st), IoResult::error);
  EXPECT_TRUE(st.link_lost);
  EXPECT_NE(st.link_lost_reason.find("heartbeat lost"), std::string::npos) << st.link_lost_reason;
  EXPECT_FALSE(st.device_error) << "a lost link is not a stimulator fault: " << st.device_error_reason;
  EXPECT_NE(drivers_->set.stimulator->last_error().find("heartbeat lost"), std::string::npos)
      << drivers_->set.stimulator->last_error();
}

TEST_F(CanScenario, SilentControllerStimulatorHoldsBaselineThenRampsDown) {
  const std::size_t gs = index_of("r_gs");
  ASSERT_LT(gs, profile_.muscles.size());
  const int channel = profile_.muscles[gs].channel;
  tick();
  int commanded = 0;
  for (int i = 0; i < 10; ++i) {
    const safety::SafeStimCommand c = command(200.0);  // clamped to each muscle's p_max
    commanded = c.channels()[gs].pw_us;
    ASSERT_EQ(drivers_->set.stimulator->write(c), IoResult::ok);
    tick();
  }
  // The posture's baseline, lower than the command, is what the stimulator must hold.
  const int baseline = send_keepalive_baseline(commanded / 2.0).channels()[gs].pw_us;
  ASSERT_GT(commanded, 20);
  ASSERT_LT(baseline, commanded);
  ASSERT_GT(baseline, 10);
  ASSERT_EQ(drivers_->set.stimulator->write(command(200.0)), IoResult::ok);
  bench_->settle();
  EXPECT_EQ(device_output(channel), commanded);
  // The controller falls silent: no heartbeat, no commands, no SYNC.
  master_->set_heartbeat_enabled(false);
  const Nanos silent_from = t_;
  bench_->advance_to(silent_from + from_ms(300));
  EXPECT_EQ(device_output(channel), baseline) << "holding the keep-alive baseline";
  bench_->advance_to(silent_from + from_ms(100) + layout_.keepalive_hold + layout_.keepalive_ramp / 2 +
                     from_ms(20));
  const int mid = device_output(channel);
  EXPECT_GT(mid, baseline / 5);
  EXPECT_LT(mid, baseline * 4 / 5) << "ramping down";
  bench_->advance_to(silent_from + from_ms(200) + layout_.keepalive_hold + layout_.keepalive_ramp);
  EXPECT_EQ(device_output(channel), 0);
  bench_->with_devices([](DeviceSimulators& d) {
    EXPECT_EQ(d.stimulator().keepalive().mode(), stim::StimMode::keepalive_off);
    EXPECT_FALSE(d.stimulator().keepalive().trip_reason().empty());
  });
  // The controller comes back: its commands are ignored (latched) and it sees why.
  master_->set_heartbeat_enabled(true);
  t_ = bench_->now();
  ASSERT_EQ(drivers_->set.stimulator->write(command(200.0)), IoResult::ok);
  tick();
  EXPECT_EQ(device_output(channel), 0);
  StimulatorStatus st;
  EXPECT_EQ(drivers_->set.stimulator->read(st), IoResult::error);
  EXPECT_NE(drivers_->set.stimulator->last_error().find("keep-alive"), std::string::npos)
      << drivers_->set.stimulator->last_error();
  // NMT start re-arms it.
  master_->send_nmt(canopen::NmtCommand::start, layout_.stimulator);
  bench_->settle();
  ASSERT_EQ(drivers_->set.stimulator->write(command(200.0)), IoResult::ok);
  bench_->settle();
  EXPECT_EQ(device_output(channel), commanded);
}

// The controller falls silent for less than the hold time (a bus-off, a stalled loop) and
// comes back: the stimulator, holding its keep-alive baseline, is reported as link_lost (not a
// device error, not a readback mismatch) and is taken over with NMT start only once the newest
// command equals what it holds, so that no output changes at the take-over
// (docs/can_protocol.md, "Keep-alive").
TEST_F(CanScenario, AStimulatorHoldingItsKeepAliveBaselineIsTakenOverAtTheHeldOutput) {
  const std::size_t gs = index_of("r_gs");
  ASSERT_LT(gs, profile_.muscles.size());
  const int channel = profile_.muscles[gs].channel;
  tick();
  for (int i = 0; i < 10; ++i) {
    write_pw(200.0);  // clamped to each muscle's p_max
    tick();
  }
  const int commanded = command(200.0).channels()[gs].pw_us;
  const safety::SafeStimCommand baseline = send_keepalive_baseline(commanded / 2.0);
  const int held = baseline.channels()[gs].pw_us;
  ASSERT_GT(held, 10);
  ASSERT_LT(held, commanded);
  write_pw(200.0);
  bench_->settle();
  ASSERT_EQ(device_output(channel), commanded);

  master_->set_heartbeat_enabled(false);  // silent: no heartbeat, no command, no SYNC
  const Nanos silent_from = t_;
  bench_->advance_to(silent_from + from_ms(200));
  ASSERT_EQ(device_mode(), stim::StimMode::keepalive_hold);
  ASSERT_EQ(device_output(channel), held);

  // Back, still asking for more than the stimulator holds: reported, not taken over.
  master_->set_heartbeat_enabled(true);
  t_ = bench_->now();
  write_pw(200.0);
  tick();
  StimulatorStatus st;
  EXPECT_EQ(drivers_->set.stimulator->read(st), IoResult::error);
  EXPECT_TRUE(st.link_lost);
  EXPECT_TRUE(st.self_holding);
  EXPECT_FALSE(st.device_error) << st.device_error_reason;
  EXPECT_NE(st.link_lost_reason.find("holding its keep-alive baseline"), std::string::npos)
      << st.link_lost_reason;
  EXPECT_NE(st.link_lost_reason.find("not taken over while channel"), std::string::npos)
      << st.link_lost_reason;
  EXPECT_EQ(drivers_->stimulator->keepalive_takeovers(), 0u);
  EXPECT_EQ(device_mode(), stim::StimMode::keepalive_hold);
  EXPECT_EQ(device_output(channel), held) << "commands are ignored while it holds";

  // The newest command is what it holds (hold_baseline's command once it has slewed there).
  ASSERT_EQ(drivers_->set.stimulator->write(baseline), IoResult::ok);
  tick();
  EXPECT_EQ(drivers_->set.stimulator->read(st), IoResult::error);
  EXPECT_NE(st.link_lost_reason.find("NMT start sent to take it over"), std::string::npos)
      << st.link_lost_reason;
  EXPECT_EQ(drivers_->stimulator->keepalive_takeovers(), 1u);
  bench_->settle();
  EXPECT_EQ(device_mode(), stim::StimMode::normal);
  EXPECT_EQ(device_output(channel), held) << "taking over changed no output";

  // In control again: the next commands are applied and read back.
  ASSERT_EQ(drivers_->set.stimulator->write(baseline), IoResult::ok);
  tick();
  EXPECT_EQ(drivers_->set.stimulator->read(st), IoResult::ok) << drivers_->set.stimulator->last_error();
  EXPECT_FALSE(st.self_holding);
  EXPECT_EQ(st.channels[gs].applied_pw_us, held);
  write_pw(200.0);
  bench_->settle();
  EXPECT_EQ(device_output(channel), commanded);
  EXPECT_EQ(drivers_->stimulator->keepalive_takeovers(), 1u);
}

TEST_F(CanScenario, ActuatorFaultQuickStopsEveryDriveAndIsReported) {
  tick();
  ASSERT_EQ(drivers_->set.actuator->play({PullDirection::ri, 20.0, {}}), IoResult::ok);
  ticks(10);
  bench_->with_devices([this](DeviceSimulators& d) {
    d.drive(PullDirection::ri).inject_fault(0x2310, bench_->now());
  });
  ticks(2);
  ActuatorStatus s;
  EXPECT_EQ(drivers_->set.actuator->read(s), IoResult::error);
  EXPECT_TRUE(s.fault);
  EXPECT_FALSE(s.busy) << "the pull is dropped";
  EXPECT_NE(drivers_->actuator->fault_reason().find("EMCY 0x2310"), std::string::npos)
      << drivers_->actuator->fault_reason();
  EXPECT_EQ(drivers_->actuator->quick_stops_sent(), 4u);
  bench_->settle();
  bench_->with_devices([](DeviceSimulators& d) {
    EXPECT_EQ(d.drive(PullDirection::ri).power_state(), cia402::PowerState::fault);
    for (PullDirection dir : {PullDirection::fo, PullDirection::ba, PullDirection::le}) {
      EXPECT_EQ(d.drive(dir).power_state(), cia402::PowerState::quick_stop_active);
    }
  });
  EXPECT_EQ(drivers_->set.actuator->play({PullDirection::fo, 10.0, {}}), IoResult::error);
}

TEST_F(CanScenario, DriveLeavingOperationEnabledWithoutEmcyIsAFaultToo) {
  tick();
  bench_->with_devices([this](DeviceSimulators& d) {
    d.drive(PullDirection::le).local_quick_stop(bench_->now());
  });
  ticks(2);
  ActuatorStatus s;
  EXPECT_EQ(drivers_->set.actuator->read(s), IoResult::error);
  EXPECT_TRUE(s.fault);
  EXPECT_NE(drivers_->actuator->fault_reason().find("quick stop active"), std::string::npos)
      << drivers_->actuator->fault_reason();
}

TEST_F(CanScenario, GarbageIsCountedLoggedAndGoesNoFurther) {
  ticks(2);
  write_pw(20.0);
  bench_->settle();
  const int channel = profile_.muscles[0].channel;
  const int before_output = device_output(channel);
  ForcePlateSample p;
  drivers_->set.force_plates->read(p);
  const std::uint64_t errors_before = master_->endpoint().errors().total();
  bench_->send_foreign(frame_from_compact("123#DEADBEEF"));          // undocumented
  bench_->send_foreign(frame_from_compact("1B0#307B00D3FF250D26"));  // sensor CRC wrong
  bench_->send_foreign(frame_from_compact("190#810F00000000000F"));  // status: PW 255 > 250
  bench_->send_foreign(frame_from_compact("710#06"));                // heartbeat: no such state
  bench_->send_foreign(frame_from_compact("210#00FF0F0000000000"));  // command: PW 255
  bench_->send_foreign(frame_from_compact("5A1#6060600000000000"));  // SDO answer to nothing
  bench_->settle();
  master_->service();
  EXPECT_GE(master_->endpoint().errors().total(), errors_before + 5);
  EXPECT_GE(master_->endpoint().errors().undocumented(), 1u);
  EXPECT_FALSE(master_->endpoint().errors().recent().empty());
  EXPECT_NE(master_->endpoint().errors().recent().back().find(":"), std::string::npos);
  ForcePlateSample after;
  drivers_->set.force_plates->read(after);
  EXPECT_EQ(after.left.sequence, p.left.sequence) << "a corrupt frame makes no sample";
  EXPECT_EQ(device_output(channel), before_output) << "the garbage command was not applied";
  bench_->with_devices([](DeviceSimulators& d) { EXPECT_GE(d.stimulator().rejected(), 1u); });
  StimulatorStatus st;
  write_pw(20.0);
  tick();
  EXPECT_EQ(drivers_->set.stimulator->read(st), IoResult::ok) << drivers_->set.stimulator->last_error();
}

TEST_F(CanScenario, ErrorPassiveAndBusOffFromErrorFrames) {
  ticks(2);
  CanFrame passive = frame_from_compact("20000004#0000000000000000");  // CAN_ERR_CRTL
  passive.data[1] = 0x20;                                               // TX_PASSIVE
  bench_->inject_error_frame(passive);
  bench_->settle();
  master_->service();
  EXPECT_EQ(master_->bus_state(), BusState::error_passive);
  EXPECT_EQ(bus_state_problem(*master_), "CAN controller error-passive");
  bench_->inject_error_frame(frame_from_compact("20000040#0000000000000000"));  // CAN_ERR_BUSOFF
  bench_->settle();
  master_->service();
  EXPECT_EQ(master_->bus_state(), BusState::bus_off);
  EXPECT_EQ(drivers_->set.stimulator->write(command(0.0)), IoResult::error);
  EXPECT_NE(drivers_->set.stimulator->last_error().find("bus-off"), std::string::npos)
      << drivers_->set.stimulator->last_error();
  ForcePlateSample p;
  EXPECT_EQ(drivers_->set.force_plates->read(p), IoResult::error);
  EXPECT_NE(drivers_->set.force_plates->last_error().find("bus-off"), std::string::npos);
  bench_->inject_error_frame(frame_from_compact("20000100#0000000000000000"));  // RESTARTED
  bench_->settle();
  master_->service();
  EXPECT_EQ(master_->bus_state(), BusState::ok);
  EXPECT_EQ(drivers_->set.stimulator->write(command(0.0)), IoResult::ok);
}

TEST_F(CanScenario, EstopPressReleaseMalformedAndLinkLoss) {
  tick();
  drivers::EstopState e;
  ASSERT_EQ(drivers_->estop->read(e), IoResult::ok) << drivers_->estop->last_error();
  EXPECT_FALSE(e.stop_requested());
  bench_->with_devices([this](DeviceSimulators& d) { d.estop().press(bench_->now()); });
  tick();
  ASSERT_EQ(drivers_->estop->read(e), IoResult::ok);
  EXPECT_TRUE(e.pressed);
  bench_->with_devices([this](DeviceSimulators& d) { d.estop().release(bench_->now()); });
  tick();
  drivers_->estop->read(e);
  EXPECT_FALSE(e.pressed);
  bench_->send_foreign(frame_from_compact("188#01FF07"));  // "pressed" with a bad complement
  tick();
  drivers_->estop->read(e);
  EXPECT_FALSE(e.pressed) << "a malformed state neither presses nor releases";
  bench_->with_devices([](DeviceSimulators& d) { d.estop().set_silent(true); });
  ticks(20);
  EXPECT_EQ(drivers_->estop->read(e), IoResult::error);
  EXPECT_TRUE(e.link_lost);
  EXPECT_TRUE(e.stop_requested()) << "a button that cannot be heard is a stop";
  EXPECT_FALSE(e.why.empty());
}

TEST_F(CanScenario, SilentSensorNodeIsReported) {
  ticks(2);
  ForcePlateSample p;
  ASSERT_EQ(drivers_->set.force_plates->read(p), IoResult::ok);
  bench_->with_devices([](DeviceSimulators& d) { d.sensors().set_silent(true); });
  ticks(40);
  ForcePlateSample after;
  EXPECT_EQ(drivers_->set.force_plates->read(after), IoResult::error);
  EXPECT_NE(drivers_->set.force_plates->last_error().find("heartbeat lost"), std::string::npos);
  EXPECT_EQ(after.left.sequence, p.left.sequence);
  EXPECT_EQ(after.left.stamp, p.left.stamp) << "the stamp ages: staleness checks see it";
}

TEST_F(CanScenario, ElectrodeErrorEmcyMarksTheChannelAndClears) {
  tick();
  const int channel = profile_.muscles[2].channel;
  bench_->with_devices([&](DeviceSimulators& d) {
    d.stimulator().inject_channel_error(channel, ChannelState::electrode_error, bench_->now());
  });
  write_pw(0.0);
  tick();
  StimulatorStatus st;
  EXPECT_EQ(drivers_->set.stimulator->read(st), IoResult::error);
  EXPECT_TRUE(st.device_error);
  EXPECT_EQ(st.channels[2].state, ChannelState::electrode_error);
  EXPECT_NE(drivers_->set.stimulator->last_error().find("0xFF10"), std::string::npos)
      << drivers_->set.stimulator->last_error();
  bench_->with_devices([&](DeviceSimulators& d) {
    d.stimulator().clear_channel_error(channel, bench_->now());
  });
  write_pw(0.0);
  tick();
  EXPECT_EQ(drivers_->set.stimulator->read(st), IoResult::ok) << drivers_->set.stimulator->last_error();
  EXPECT_EQ(st.channels[2].state, ChannelState::ok);
}

}  // namespace
}  // namespace stance::can::testing
