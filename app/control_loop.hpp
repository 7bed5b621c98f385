#pragma once
// One control tick of design.md, hardware-agnostic: read the drivers, measure, decide,
// control, interlock, write. The same object runs against simulated and CAN drivers; time
// is passed in so the caller chooses lock-step virtual time or a paced monotonic clock.
#include <mutex>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "app/motion_signals.hpp"
#include "app/tick_record.hpp"
#include "config/profile.hpp"
#include "control/cop_controller.hpp"
#include "control/pd_gravity.hpp"
#include "drivers/estop_input.hpp"
#include "drivers/interfaces.hpp"
#include "safety/interlock.hpp"
#include "safety/monitor.hpp"
#include "safety/safety_config.hpp"
#include "safety/watchdog.hpp"
#include "states/supervisor.hpp"

namespace stance::app {

enum class StimulationMode { none, baseline, feedback };
std::optional<StimulationMode> parse_stimulation_mode(std::string_view s);

struct LoopOptions {
  StimulationMode stimulation = StimulationMode::feedback;
  double gain_scale = 1.0;  // multiplies every PID gain (stance trial --gain-scale)
  // Checks, thresholds and per-flag actions (config/safety.toml; safety_config.hpp defaults).
  safety::SafetyConfig safety = safety::default_safety_config();
};

class ControlLoop {
 public:
  ControlLoop(const config::Profile& profile, drivers::DriverSet& drivers,
              const LoopOptions& options);

  // Runs one tick at `now` with at most one operator command.
  const TickRecord& tick(Nanos now, const std::optional<states::Command>& command);

  const states::Decision& decision() const { return decision_; }
  const std::vector<states::Event>& events() const { return events_; }  // of the last tick
  const states::SupervisorConfig& supervisor_config() const { return supervisor_; }
  const config::Profile& profile() const { return profile_; }
  const TickRecord& last() const { return record_; }
  const MotionSignals& signals() const { return signals_; }
  // The request of the last tick before the interlock (per muscle, profile order, µs): the
  // controller's output, blended across a controller switch.
  const std::vector<double>& request() const { return request_; }

  // --- safety (safety/monitor.hpp): the checks' flags and demand of the last tick.
  const safety::SafetyMonitor& safety() const { return monitor_; }
  // The e-stop input, read every tick like a driver (pressed or unheard: stim_off at once).
  // Not owned; nullptr detaches.
  void attach_estop_input(drivers::EstopInput* input) { estop_ = input; }
  // How long the tick just run took, as the caller measured it: the next tick's overrun check.
  void note_tick_duration(Nanos measured) { last_tick_duration_ = measured; }

  // --- the watchdog, independent of tick() (safety/watchdog.hpp). The interlock's
  // hold-baseline command for the last tick; before the first tick, every channel at 0.
  const safety::SafeStimCommand& hold_command() const { return *hold_; }
  // Virtual time (simulation): during a stall the session polls at each missed tick's time;
  // when the deadline plus margin has passed it writes hold_command() and returns true.
  bool poll_watchdog(Nanos now);
  // A watchdog on another thread writes its hold through here (the stimulator is locked
  // for the write); it then reports the firing with note_watchdog_firing before the next tick.
  void write_from_watchdog(const safety::SafeStimCommand& hold);
  void note_watchdog_firing(const safety::WatchdogFiring& firing,
                            const safety::SafeStimCommand& written);
  // The period and margin a watchdog of this loop keeps (config/safety.toml).
  safety::WatchdogConfig watchdog_config() const { return {period_, options_.safety.watchdog_margin}; }
  // Holds the stimulator against the watchdog's writes while a simulated subject reads what
  // it was given (SimSession advancing its physics).
  std::unique_lock<std::mutex> lock_stimulator() { return std::unique_lock(stimulator_mutex_); }

 private:
  void read_sensors();
  // The request of the controller the Decision selects, blended from the previous source's
  // over [control] blend_s when the source changes (bumpless switch, issue 14).
  std::span<const double> controller_request(Nanos now, control::Setpoint& sp,
                                             const control::CopMeasurement& cop);
  std::optional<std::string> joint_sensors_problem() const;
  safety::CheckContext check_context(Nanos now, const control::CopMeasurement& cop) const;

  const config::Profile& profile_;
  drivers::DriverSet& drivers_;
  LoopOptions options_;
  states::SupervisorConfig supervisor_;
  control::CopController controller_;
  // Seed 002 §IV.A PD + gravity for `joint` mode; empty when the profile cannot drive it
  // (joint_unavailable_ says why, and `controller joint` is refused with it).
  std::optional<control::PdGravity> joint_controller_;
  std::string joint_unavailable_;
  control::JointVector joint_reference_{};
  bool have_joint_reference_ = false;
  // Which controller's output the request follows, and the blend from the previous one's.
  config::ControllerMode source_ = config::ControllerMode::cop;
  bool blending_ = false;
  Nanos blend_start_ = 0;
  Nanos blend_duration_ = 0;
  std::vector<double> blend_offset_;  // the request when the blend started
  // The bound on the request's change per channel per tick during a blend (issue 14: "at
  // most 5 us per channel per tick across the switch"), well inside the site slew limit.
  static constexpr double kBlendStepUs = 5.0;
  std::vector<double> request_;       // this tick's request before the interlock
  bool request_closed_loop_ = false;
  config::ControllerMode blend_from_ = config::ControllerMode::cop;
  control::FeedbackStatus cop_status_ = control::FeedbackStatus::open_loop;
  double c_ap_ = 0.0, c_ml_ = 0.0;
  safety::Interlock interlock_;
  safety::SafetyMonitor monitor_;
  MotionSignals signals_;

  states::Decision decision_;
  std::vector<states::Event> events_;
  TickRecord record_;
  std::uint64_t tick_count_ = 0;

  ForcePlateSample plates_{};
  WalkerSample walker_{};
  JointSample joints_{};
  ActuatorStatus actuator_{};
  StimulatorStatus stim_status_{};
  std::vector<double> zero_request_;

  // Safety inputs from outside the DriverSet, and the watchdog's side of the loop.
  Nanos period_ = 0;
  drivers::EstopInput* estop_ = nullptr;
  drivers::EstopState estop_state_{};
  Nanos last_tick_duration_ = 0;
  safety::Watchdog watchdog_;  // kicked by tick(), polled by poll_watchdog()
  std::optional<safety::SafeStimCommand> hold_;
  std::optional<safety::WatchdogFiring> firing_;  // reported, not yet seen by a tick
  std::mutex stimulator_mutex_;  // the stimulator is written from the watchdog's thread too
};

}  // namespace stance::app
