#pragma once
// Seeded random operator commands, sensor values and faults for the randomised tests: NaN,
// huge and negative sensor values, sensors that stop or freeze, stimulator readback and
// channel faults, the e-stop input, loop overruns, watchdog firings and corrupt controller
// requests. Both rigs (pure_rig.hpp: the pure parts; loop_rig.hpp: the real ControlLoop on
// fake drivers) draw from this, so they exercise the same space.
#include <optional>
#include <random>
#include <vector>

#include "fixtures.hpp"
#include "states/types.hpp"

namespace stance::safety::testing {

struct Faults {
  enum class Sensor { healthy, off, stuck, nan, huge, negative, noise };
  Sensor plate_left{}, plate_right{}, walker{}, joints{};
  bool readback_wrong = false;
  bool channel_error = false;
  bool device_error = false;
  bool status_stale = false;
  bool estop_input = false;
  bool overrun = false;
  bool watchdog = false;
  enum class Request { fine, nan, inf, huge, negative, random } request{};
};

class RandomInputs {
 public:
  explicit RandomInputs(std::uint64_t seed) : rng_(seed) {}

  // Half the time everything heals (so acks can succeed and every state is reached);
  // otherwise each fault is drawn anew. `s` is what a stuck sensor will repeat.
  void randomise(const Sensors& s);
  // 4 % of ticks carry one of the operator's commands (some of them refused, some bogus).
  std::optional<states::Command> command();
  // Fresh samples at `now`, then the active sensor and stimulator-status faults on top.
  void sample(Sensors& s, Nanos now, bool standing);
  // The active request fault applied to a controller's request.
  void corrupt(std::vector<double>& request);
  // After the stimulator applied a command: a readback fault changes what it reports.
  void after_apply(Sensors& s) const;

  bool one_in(int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng_) == 0; }
  const Faults& faults() const { return faults_; }
  std::mt19937_64& rng() { return rng_; }

 private:
  double corrupt(double v, Faults::Sensor mode);

  std::mt19937_64 rng_;
  Faults faults_;
  ForcePlateSample stuck_plates_{};
  WalkerSample stuck_walker_{};
  JointSample stuck_joints_{};
  Nanos status_stamp_ = 0;
};

}  // namespace stance::safety::testing
