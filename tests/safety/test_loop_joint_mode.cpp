// A profile that starts in joint mode ([control] mode = "joint", issue 14) on the real
// ControlLoop: refused at construction without joint sensors, naming control.mode; with them,
// the loop starts on the CoP controller's open-loop baseline and the joint controller only
// takes over once the supervisor closes the loop.
#include <gtest/gtest.h>

#include <stdexcept>

#include "app/control_loop.hpp"
#include "config/load.hpp"
#include "fake_drivers.hpp"

namespace stance::safety::testing {
namespace {

TEST(LoopJointMode, AJointProfileWithoutJointSensorsIsRefusedNamingControlMode) {
  config::Profile profile = config::load_profile_by_name("S1");
  profile.control.mode = config::ControllerMode::joint;
  Bench bench(profile);
  drivers::DriverSet drivers = make_fake_drivers(bench);
  drivers.joints.reset();
  try {
    app::ControlLoop loop(profile, drivers, app::LoopOptions{});
    FAIL() << "a joint-mode profile without joint sensors was accepted";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("control.mode = \"joint\""), std::string::npos) << what;
    EXPECT_NE(what.find("joint sensors"), std::string::npos) << what;
  }
}

TEST(LoopJointMode, SeatedTicksOfAJointProfileAreTheCopControllersZeroBaseline) {
  config::Profile profile = config::load_profile_by_name("S1");
  profile.control.mode = config::ControllerMode::joint;
  Bench bench(profile);
  drivers::DriverSet drivers = make_fake_drivers(bench);
  app::ControlLoop loop(profile, drivers, app::LoopOptions{});
  EXPECT_EQ(loop.decision().controller, config::ControllerMode::joint);
  for (int k = 1; k <= 10; ++k) {
    bench.now = from_ms(10 * k);
    const app::TickRecord& r = loop.tick(bench.now, std::nullopt);
    EXPECT_EQ(r.controller, config::ControllerMode::cop) << "open loop: no joint controller yet";
    EXPECT_FALSE(r.has_joint_error);
    for (double pw : loop.request()) EXPECT_EQ(pw, 0.0);
  }
}

}  // namespace
}  // namespace stance::safety::testing
