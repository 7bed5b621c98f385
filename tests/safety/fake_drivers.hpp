#pragma once
// Drivers for the real ControlLoop that read and write plain memory (ros2_control style:
// controllers are tested against plain memory). A Bench holds what the sensors report and
// what reached the stimulator; the test sets the sensors before each tick. Thread-safe where
// the watchdog's thread writes (the stimulator), so ThreadSanitizer can check the loop.
#include <functional>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "drivers/estop_input.hpp"
#include "drivers/interfaces.hpp"
#include "fixtures.hpp"

namespace stance::safety::testing {

struct WrittenCommand {
  Nanos at = 0;  // Bench::clock() when written
  std::thread::id by;
  SafeStimCommand command;
};

class Bench {
 public:
  explicit Bench(const config::Profile& p, std::uint64_t seed = 1) : sensors(p, seed) {}

  Sensors sensors;
  Nanos now = 0;              // the actuator's clock
  Nanos pull_until = -1;      // a pull plays until then
  bool estop_pressed = false;
  std::function<void()> on_plate_read;  // a stall hook for the thread test
  std::function<Nanos()> clock = [this] { return now; };

  void record(const SafeStimCommand& c) {
    std::lock_guard lock(mutex_);
    sensors.apply(c);
    if (after_write) after_write(sensors);
    log_.push_back({clock(), std::this_thread::get_id(), c});
  }
  std::function<void(Sensors&)> after_write;  // readback faults, called under the lock
  std::vector<WrittenCommand> log() {
    std::lock_guard lock(mutex_);
    return log_;
  }
  std::optional<SafeStimCommand> last_written() {
    std::lock_guard lock(mutex_);
    if (log_.empty()) return std::nullopt;
    return log_.back().command;
  }
  StimulatorStatus status() {
    std::lock_guard lock(mutex_);
    return sensors.stim;
  }
  void clear_log() {
    std::lock_guard lock(mutex_);
    log_.clear();
  }

 private:
  std::mutex mutex_;
  std::vector<WrittenCommand> log_;
};

class FakeStimulator final : public drivers::Stimulator {
 public:
  explicit FakeStimulator(Bench& b) : b_(b) {}
  std::string_view device_name() const override { return "fake_stimulator"; }

 protected:
  drivers::IoResult do_write(const SafeStimCommand& c) override {
    b_.record(c);
    return drivers::IoResult::ok;
  }
  drivers::IoResult do_read(StimulatorStatus& s) override {
    s = b_.status();
    return drivers::IoResult::ok;
  }

 private:
  Bench& b_;
};

class FakePlates final : public drivers::ForcePlates {
 public:
  explicit FakePlates(Bench& b) : b_(b) {}
  std::string_view device_name() const override { return "fake_plates"; }

 protected:
  drivers::IoResult do_read(ForcePlateSample& s) override {
    if (b_.on_plate_read) b_.on_plate_read();
    s = b_.sensors.plates;
    return drivers::IoResult::ok;
  }

 private:
  Bench& b_;
};

class FakeWalker final : public drivers::WalkerHandles {
 public:
  explicit FakeWalker(Bench& b) : b_(b) {}
  std::string_view device_name() const override { return "fake_walker"; }

 protected:
  drivers::IoResult do_read(WalkerSample& s) override {
    s = b_.sensors.walker;
    return drivers::IoResult::ok;
  }

 private:
  Bench& b_;
};

class FakeJoints final : public drivers::JointSensors {
 public:
  explicit FakeJoints(Bench& b) : b_(b) {}
  std::string_view device_name() const override { return "fake_joints"; }

 protected:
  drivers::IoResult do_read(JointSample& s) override {
    s = b_.sensors.joints;
    return drivers::IoResult::ok;
  }

 private:
  Bench& b_;
};

class FakeActuator final : public drivers::PerturbationActuator {
 public:
  explicit FakeActuator(Bench& b) : b_(b) {}
  std::string_view device_name() const override { return "fake_actuator"; }

 protected:
  drivers::IoResult do_play(const PullProfile& pull) override {
    if (b_.now < b_.pull_until) return drivers::IoResult::error;
    b_.pull_until = b_.now + pull.shape.total();
    force_n_ = pull.peak_n;
    return drivers::IoResult::ok;
  }
  drivers::IoResult do_read(ActuatorStatus& s) override {
    s = b_.sensors.actuator;
    s.busy = b_.now < b_.pull_until;
    s.force_n = s.busy ? force_n_ : 0.0;
    return drivers::IoResult::ok;
  }

 private:
  Bench& b_;
  double force_n_ = 0.0;
};

class FakeEstop final : public drivers::EstopInput {
 public:
  explicit FakeEstop(Bench& b) : b_(b) {}
  std::string_view device_name() const override { return "fake_estop"; }

 protected:
  drivers::IoResult do_read(drivers::EstopState& s) override {
    s.pressed = b_.estop_pressed;
    s.link_lost = false;
    s.stamp = b_.now;
    s.why = b_.estop_pressed ? "button pressed" : "";
    return drivers::IoResult::ok;
  }

 private:
  Bench& b_;
};

// Configured and active, ready for a ControlLoop.
inline drivers::DriverSet make_fake_drivers(Bench& b) {
  drivers::DriverSet d;
  d.stimulator = std::make_unique<FakeStimulator>(b);
  d.force_plates = std::make_unique<FakePlates>(b);
  d.walker = std::make_unique<FakeWalker>(b);
  d.joints = std::make_unique<FakeJoints>(b);
  d.actuator = std::make_unique<FakeActuator>(b);
  std::string error;
  EXPECT_EQ(d.bring_up(error), drivers::IoResult::ok) << error;
  return d;
}

}  // namespace stance::safety::testing
