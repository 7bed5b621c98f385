// Each fault mode against the real simulated drivers: an injected World is compared with an
// identical World read without faults, so the difference is exactly what the fault did.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "config/load.hpp"
#include "safety/interlock.hpp"
#include "sim/fault_injection/estop_button.hpp"
#include "sim/fault_injection/fault_injector.hpp"
#include "sim/sim_drivers.hpp"

namespace stance::sim::faults {
namespace {

const config::Profile& s1() {
  static const config::Profile p = config::load_profile_by_name("S1");
  return p;
}

FaultSpec fault(std::string_view target, Mode mode, double onset_s,
                std::optional<double> duration_s = std::nullopt) {
  ParsedTarget t = parse_target(target);
  EXPECT_TRUE(t.target) << t.error;
  FaultSpec s;
  s.target = *t.target;
  s.mode = mode;
  s.onset = from_seconds(onset_s);
  if (duration_s) s.duration = from_seconds(*duration_s);
  return s;
}

constexpr Nanos kTick = from_ms(10);

// A World with injected drivers and a twin World with plain drivers, same seed.
struct Rig {
  explicit Rig(std::vector<FaultSpec> faults, std::uint64_t seed = 11)
      : world(s1(), options(seed)),
        twin(s1(), options(seed)),
        injector(std::move(faults), seed),
        drivers(make_sim_drivers(world)),
        plain(make_sim_drivers(twin)) {
    injector.install(drivers, world);
    std::string error;
    EXPECT_EQ(drivers.bring_up(error), drivers::IoResult::ok) << error;
    EXPECT_EQ(plain.bring_up(error), drivers::IoResult::ok) << error;
  }
  static SimOptions options(std::uint64_t seed) {
    SimOptions o;
    o.seed = seed;
    return o;
  }
  void advance() {
    t += kTick;
    world.advance_to(t);
    twin.advance_to(t);
  }

  World world, twin;
  FaultInjector injector;
  drivers::DriverSet drivers, plain;
  Nanos t = 0;
};

// Reads plates, walker and joints from both sets (same order, so both Worlds draw the same
// sensor noise) and returns the two plate samples.
struct Reads {
  drivers::IoResult plates_r, walker_r, joints_r;
  ForcePlateSample plates, plates_ref;
  WalkerSample walker, walker_ref;
  JointSample joints, joints_ref;
};
Reads read_all(Rig& rig, Reads& keep) {
  Reads& r = keep;
  r.plates_r = rig.drivers.force_plates->read(r.plates);
  rig.plain.force_plates->read(r.plates_ref);
  r.walker_r = rig.drivers.walker->read(r.walker);
  rig.plain.walker->read(r.walker_ref);
  r.joints_r = rig.drivers.joints->read(r.joints);
  rig.plain.joints->read(r.joints_ref);
  return r;
}

// Rung 1 has no engine: a subject_engine fault is refused at install, naming the subject, and
// the driver set is left as it was.
TEST(FaultInjector, SubjectEngineFaultIsRefusedForTheTwoPlaneSubject) {
  World world(s1(), SimOptions{});
  FaultInjector injector({fault("subject_engine", Mode::nan, 1.0)}, 1);
  drivers::DriverSet set = make_sim_drivers(world);
  const drivers::ForcePlates* plates = set.force_plates.get();
  try {
    injector.install(set, world);
    ADD_FAILURE() << "install accepted a subject_engine fault on the two-plane subject";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("subject_engine"), std::string::npos) << what;
    EXPECT_NE(what.find("two-plane"), std::string::npos) << what;
    EXPECT_NE(what.find("3d"), std::string::npos) << what;
  }
  EXPECT_EQ(set.force_plates.get(), plates);
  EXPECT_THROW(injector.corrupt_subject_until(from_seconds(2.0)), std::logic_error);
}

TEST(FaultInjector, WithoutFaultsTheDecoratorsChangeNothing) {
  Rig rig({});
  Reads r{};
  for (int i = 0; i < 50; ++i) {
    rig.advance();
    read_all(rig, r);
    ASSERT_EQ(r.plates_r, drivers::IoResult::ok);
    EXPECT_EQ(r.plates.left.wrench.fz, r.plates_ref.left.wrench.fz);
    EXPECT_EQ(r.plates.right.wrench.my, r.plates_ref.right.wrench.my);
    EXPECT_EQ(r.walker.left.z, r.walker_ref.left.z);
    EXPECT_EQ(r.joints.angle[3], r.joints_ref.angle[3]);
    EXPECT_EQ(r.plates.left.stamp, rig.t);
  }
  EXPECT_NE(rig.drivers.force_plates->device_name().find("fault_injected"), std::string::npos);
}

TEST(FaultInjector, OffSilencesOnePlateAndItsStampAges) {
  Rig rig({fault("force_plate.left", Mode::off, 0.2, 0.3)});
  Reads r{};
  Nanos last_left = 0;
  for (int i = 0; i < 70; ++i) {
    rig.advance();
    read_all(rig, r);
    ASSERT_EQ(r.plates_r, drivers::IoResult::ok);  // the right plate still delivers
    EXPECT_EQ(r.plates.right.stamp, rig.t);
    if (rig.t < from_seconds(0.2) || rig.t >= from_seconds(0.5)) {
      EXPECT_EQ(r.plates.left.stamp, rig.t);
      last_left = rig.t;
    } else {
      EXPECT_EQ(r.plates.left.stamp, last_left);  // old sample kept, stamp ages
      EXPECT_EQ(r.plates.left.stamp, from_seconds(0.2) - kTick);
    }
  }
}

TEST(FaultInjector, BothPlatesOffIsAnErrorThatLeavesTheSampleAlone) {
  Rig rig({fault("force_plate.left", Mode::off, 0.1), fault("force_plate.right", Mode::off, 0.1)});
  Reads r{};
  for (int i = 0; i < 9; ++i) {
    rig.advance();
    read_all(rig, r);
  }
  const ForcePlateSample before = r.plates;
  rig.advance();
  read_all(rig, r);
  EXPECT_EQ(r.plates_r, drivers::IoResult::error);
  EXPECT_NE(rig.drivers.force_plates->last_error().find("injected"), std::string::npos);
  EXPECT_EQ(r.plates.left.stamp, before.left.stamp);
  EXPECT_EQ(r.plates.right.wrench.fz, before.right.wrench.fz);
}

TEST(FaultInjector, StuckFreezesValuesWhileStampsAdvance) {
  Rig rig({fault("walker", Mode::stuck, 0.1, 0.5)});
  Reads r{};
  std::optional<WalkerSample> frozen;
  int changed_after = 0;
  for (int i = 0; i < 80; ++i) {
    rig.advance();
    read_all(rig, r);
    ASSERT_EQ(r.walker_r, drivers::IoResult::ok);
    EXPECT_EQ(r.walker.stamp, rig.t);
    if (rig.t >= from_seconds(0.1) && rig.t < from_seconds(0.6)) {
      if (!frozen) frozen = r.walker;
      EXPECT_EQ(r.walker.left.z, frozen->left.z);
      EXPECT_EQ(r.walker.right.x, frozen->right.x);
    } else if (rig.t >= from_seconds(0.6)) {
      changed_after += r.walker.left.z != frozen->left.z;
      EXPECT_EQ(r.walker.left.z, r.walker_ref.left.z);
    }
  }
  EXPECT_GT(changed_after, 15);  // noise is back once the fault ends
}

TEST(FaultInjector, NoiseDriftAndOffsetAddExactlyWhatTheySay) {
  FaultSpec noise = fault("force_plate.left.fz", Mode::noise, 0.0);
  noise.magnitude = 20.0;
  FaultSpec drift = fault("force_plate.right.fz", Mode::drift, 0.5);
  drift.magnitude = 10.0;  // N per second
  FaultSpec offset = fault("joint_sensors.r_knee_fe", Mode::offset, 0.0);
  offset.magnitude = 0.2;
  Rig rig({noise, drift, offset});
  Reads r{};
  double sum = 0.0, sum2 = 0.0;
  int n = 0;
  for (int i = 0; i < 1000; ++i) {
    rig.advance();
    read_all(rig, r);
    const double d = r.plates.left.wrench.fz - r.plates_ref.left.wrench.fz;
    sum += d;
    sum2 += d * d;
    ++n;
    EXPECT_EQ(r.plates.left.wrench.mx, r.plates_ref.left.wrench.mx);  // only the axis named
    const double expected_drift = rig.t >= from_seconds(0.5) ? 10.0 * to_seconds(rig.t - from_seconds(0.5)) : 0.0;
    EXPECT_NEAR(r.plates.right.wrench.fz - r.plates_ref.right.wrench.fz, expected_drift, 1e-9);
    EXPECT_NEAR(r.joints.angle[static_cast<std::size_t>(Joint::r_knee_fe)] -
                    r.joints_ref.angle[static_cast<std::size_t>(Joint::r_knee_fe)],
                0.2, 1e-12);
    EXPECT_EQ(r.joints.angle[static_cast<std::size_t>(Joint::l_knee_fe)],
              r.joints_ref.angle[static_cast<std::size_t>(Joint::l_knee_fe)]);
    EXPECT_EQ(r.joints.velocity[static_cast<std::size_t>(Joint::r_knee_fe)],
              r.joints_ref.velocity[static_cast<std::size_t>(Joint::r_knee_fe)]);
  }
  const double mean = sum / n;
  const double sd = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(mean, 0.0, 2.0);
  EXPECT_NEAR(sd, 20.0, 2.0);
}

TEST(FaultInjector, NanAndOutOfRangeReplaceValuesAtTheirRate) {
  FaultSpec nan = fault("walker.right", Mode::nan, 0.0);
  nan.rate = 0.25;
  FaultSpec oor = fault("force_plate.left.fz", Mode::out_of_range, 0.0);
  FaultSpec oor_joint = fault("joint_sensors.trunk_pitch", Mode::out_of_range, 0.0);
  oor_joint.magnitude = -7.0;
  Rig rig({nan, oor, oor_joint});
  Reads r{};
  int nans = 0;
  const int n = 2000;
  for (int i = 0; i < n; ++i) {
    rig.advance();
    read_all(rig, r);
    const bool hit = std::isnan(r.walker.right.x);
    EXPECT_EQ(hit, std::isnan(r.walker.right.z));  // all the handle's components together
    EXPECT_FALSE(std::isnan(r.walker.left.x));
    nans += hit;
    EXPECT_EQ(r.plates.left.wrench.fz, default_out_of_range(TargetDevice::force_plate_left));
    EXPECT_EQ(r.joints.angle[0], -7.0);
  }
  EXPECT_NEAR(static_cast<double>(nans) / n, 0.25, 0.03);
}

TEST(FaultInjector, DelayDeliversTheSampleTakenThatLongAgo) {
  FaultSpec delay = fault("joint_sensors", Mode::delay, 0.5, 1.0);
  delay.magnitude = 0.2;
  Rig rig({delay});
  Reads r{};
  std::vector<JointSample> reference;
  for (int i = 0; i < 200; ++i) {
    rig.advance();
    read_all(rig, r);
    reference.push_back(r.joints_ref);
    ASSERT_EQ(r.joints_r, drivers::IoResult::ok);
    if (rig.t >= from_seconds(0.5) && rig.t < from_seconds(1.5)) {
      EXPECT_EQ(r.joints.stamp, rig.t - from_seconds(0.2));
      EXPECT_EQ(r.joints.angle[1], reference[reference.size() - 21].angle[1]);
    } else {
      EXPECT_EQ(r.joints.stamp, rig.t);
    }
  }
}

TEST(FaultInjector, DropLosesAFractionOfSamples) {
  FaultSpec drop = fault("walker", Mode::drop, 0.0);
  drop.rate = 0.3;
  Rig rig({drop});
  Reads r{};
  int lost = 0;
  const int n = 2000;
  for (int i = 0; i < n; ++i) {
    rig.advance();
    read_all(rig, r);
    lost += r.walker_r == drivers::IoResult::error;
    if (r.walker_r == drivers::IoResult::ok) {
      EXPECT_EQ(r.walker.stamp, rig.t);
    }
  }
  EXPECT_NEAR(static_cast<double>(lost) / n, 0.3, 0.03);
}

TEST(FaultInjector, SameSeedSameFaultsAndAnotherFaultDoesNotShiftTheStream) {
  auto trace = [](std::vector<FaultSpec> faults) {
    Rig rig(std::move(faults), 5);
    Reads r{};
    std::vector<double> out;
    for (int i = 0; i < 100; ++i) {
      rig.advance();
      read_all(rig, r);
      out.push_back(r.plates.left.wrench.fz);
    }
    return out;
  };
  FaultSpec noise = fault("force_plate.left.fz", Mode::noise, 0.0);
  noise.magnitude = 5.0;
  FaultSpec other = fault("walker", Mode::noise, 0.0);
  other.magnitude = 3.0;
  EXPECT_EQ(trace({noise}), trace({noise}));
  EXPECT_EQ(trace({noise}), trace({noise, other}));
}

// A command through the real interlock (the only producer of SafeStimCommand).
safety::SafeStimCommand command_all(safety::Interlock& interlock, Nanos now, double pw) {
  std::vector<double> request(s1().muscles.size(), pw);
  safety::InterlockContext ctx;
  ctx.now = now;
  return interlock.apply(request, ctx);
}

TEST(FaultInjector, StimulatorChannelFailureStatusErrorAndReadbackMismatch) {
  const int failed = s1().muscles[0].channel;
  const int flaky = s1().muscles[1].channel;
  FaultSpec mismatch = fault("stimulator.channel." + std::to_string(s1().muscles[2].channel),
                             Mode::readback_mismatch, 0.0);
  FaultSpec status = fault("stimulator", Mode::status_error, 0.3, 0.1);
  Rig rig({fault("stimulator.channel." + std::to_string(failed), Mode::channel_failure, 0.0),
           fault("stimulator.channel." + std::to_string(flaky), Mode::status_error, 0.0),
           mismatch, status});
  safety::Interlock interlock(s1());
  for (int i = 0; i < 40; ++i) {
    rig.advance();
    const safety::SafeStimCommand cmd = command_all(interlock, rig.t, 1000.0);
    ASSERT_EQ(rig.drivers.stimulator->write(cmd), drivers::IoResult::ok);
    ASSERT_TRUE(rig.injector.stimulator()->last_command());
    EXPECT_EQ(rig.injector.stimulator()->last_command()->sequence(), cmd.sequence());
    StimulatorStatus st;
    ASSERT_EQ(rig.drivers.stimulator->read(st), drivers::IoResult::ok);
    ASSERT_EQ(st.channels.size(), cmd.channels().size());
    EXPECT_EQ(st.channels[0].state, ChannelState::output_error);
    EXPECT_EQ(st.channels[0].applied_pw_us, 0);
    // The muscle itself gets nothing: the output stage failed, not just its report.
    EXPECT_EQ(rig.world.muscles().units()[0].applied_pw_us, 0);
    EXPECT_EQ(st.channels[1].state, ChannelState::electrode_error);
    EXPECT_EQ(st.channels[1].applied_pw_us, cmd.channels()[1].pw_us);
    EXPECT_EQ(st.channels[2].applied_pw_us, cmd.channels()[2].pw_us + 20);
    EXPECT_EQ(st.channels[3].applied_pw_us, cmd.channels()[3].pw_us);
    EXPECT_EQ(st.channels[3].state, ChannelState::ok);
    EXPECT_EQ(st.device_error, status.active_at(rig.t));
  }
}

TEST(FaultInjector, ActuatorFaultRefusesToPlayAndStuckPullingHolds) {
  FaultSpec stuck = fault("actuator", Mode::stuck_pulling, 1.0, 2.0);
  stuck.magnitude = 30.0;
  stuck.direction = PullDirection::ba;
  Rig rig({fault("actuator", Mode::fault, 0.0, 0.5), stuck});
  PullProfile pull;
  pull.peak_n = 20.0;
  ActuatorStatus st;
  rig.advance();
  EXPECT_EQ(rig.drivers.actuator->play(pull), drivers::IoResult::error);
  EXPECT_NE(rig.drivers.actuator->last_error().find("faulted"), std::string::npos);
  ASSERT_EQ(rig.drivers.actuator->read(st), drivers::IoResult::ok);
  EXPECT_TRUE(st.fault);
  while (rig.t < from_seconds(0.5)) rig.advance();
  rig.drivers.actuator->read(st);
  EXPECT_FALSE(st.fault);
  EXPECT_FALSE(st.busy);
  while (rig.t < from_seconds(3.5)) {
    rig.advance();
    rig.drivers.actuator->read(st);
    if (rig.t >= from_seconds(1.2) && rig.t < from_seconds(2.8)) {
      EXPECT_TRUE(st.busy);
      EXPECT_EQ(st.direction, PullDirection::ba);
      EXPECT_NEAR(st.force_n, 30.0, 1e-9);
      EXPECT_EQ(rig.drivers.actuator->play(pull), drivers::IoResult::error);
    }
    if (rig.t >= from_seconds(3.1)) {
      EXPECT_FALSE(st.busy);
    }
  }
}

TEST(FaultInjector, LoopStallAndEstopWindows) {
  FaultSpec stall = fault("control_loop", Mode::stall, 2.0, 0.3);
  Rig rig({stall, fault("estop_input", Mode::press, 5.0)});
  EXPECT_FALSE(rig.injector.loop_stalled(from_seconds(1.99)));
  EXPECT_TRUE(rig.injector.loop_stalled(from_seconds(2.0)));
  EXPECT_TRUE(rig.injector.loop_stalled(from_seconds(2.29)));
  EXPECT_FALSE(rig.injector.loop_stalled(from_seconds(2.3)));
  EXPECT_FALSE(rig.injector.estop_pressed(from_seconds(4.9)));
  EXPECT_TRUE(rig.injector.estop_pressed(from_seconds(50.0)));
  EXPECT_EQ(rig.injector.active_at(from_seconds(2.1)).size(), 1u);
}

TEST(FaultInjector, TheSimulatedEstopButtonReadsPressedWhileThePressLasts) {
  Rig rig({fault("estop_input", Mode::press, 0.5, 0.2)});
  SimEstopButton button(rig.injector, rig.world);
  ASSERT_EQ(button.configure(), drivers::IoResult::ok);
  ASSERT_EQ(button.activate(), drivers::IoResult::ok);
  int pressed = 0;
  for (int i = 0; i < 100; ++i) {
    rig.advance();
    drivers::EstopState st;
    ASSERT_EQ(button.read(st), drivers::IoResult::ok);
    EXPECT_EQ(st.stamp, rig.t);
    EXPECT_FALSE(st.link_lost);
    EXPECT_EQ(st.stop_requested(), rig.t >= from_seconds(0.5) && rig.t < from_seconds(0.7));
    pressed += st.pressed;
  }
  EXPECT_EQ(pressed, 20);
}

// A driver that is not simulated, as a CAN driver would be.
class HardwarePlates final : public drivers::ForcePlates {
 public:
  std::string_view device_name() const override { return "can_force_plates"; }

 protected:
  drivers::IoResult do_read(ForcePlateSample&) override { return drivers::IoResult::ok; }
};

TEST(FaultInjector, RefusesRealDriversWithAClearMessageAndChangesNothing) {
  World world(s1(), SimOptions{});
  drivers::DriverSet set = make_sim_drivers(world);
  set.force_plates = std::make_unique<HardwarePlates>();
  const drivers::Stimulator* stimulator_before = set.stimulator.get();
  FaultInjector injector({fault("force_plate.left", Mode::off, 0.0)}, 1);
  try {
    injector.install(set, world);
    FAIL() << "installed on a hardware driver";
  } catch (const InjectionRefused& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("can_force_plates"), std::string::npos) << what;
    EXPECT_NE(what.find("only in simulation"), std::string::npos) << what;
  }
  EXPECT_EQ(set.stimulator.get(), stimulator_before);
  EXPECT_EQ(injector.stimulator(), nullptr);
}

TEST(FaultInjector, RefusesAChannelTheProfileDoesNotHaveAndConfiguredDrivers) {
  World world(s1(), SimOptions{});
  drivers::DriverSet set = make_sim_drivers(world);
  FaultInjector bad_channel({fault("stimulator.channel.99", Mode::channel_failure, 0.0)}, 1);
  EXPECT_THROW(bad_channel.install(set, world), std::invalid_argument);
  EXPECT_FALSE(check_against_profile(fault("stimulator.channel.99", Mode::channel_failure, 0.0),
                                     s1()).empty());
  std::string error;
  ASSERT_EQ(set.bring_up(error), drivers::IoResult::ok);
  FaultInjector late({}, 1);
  EXPECT_THROW(late.install(set, world), std::logic_error);
  EXPECT_THROW(FaultInjector({fault("control_loop", Mode::stall, 1.0)}, 1), std::invalid_argument);
}

}  // namespace
}  // namespace stance::sim::faults
