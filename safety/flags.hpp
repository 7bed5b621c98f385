#pragma once
// Safety flags are plain data, false == healthy, each with the reason and when it rose
// (design.md, PX4's failsafe style). The checks (safety/monitor.hpp) raise and lower them;
// the fault policy maps raised flags to actions; the supervisor latches them.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "core/time.hpp"

namespace stance::safety {

// One list, so the enum, its spelling and the config keys can never drift apart. The
// spelling of each flag is its identifier: recordings, scenarios and config/safety.toml use it.
#define STANCE_SAFETY_FLAGS(X)                                                              \
  /* sensors: no new sample, bit-identical samples, NaN/inf, values no sensor can read */ \
  X(force_plate_left_stale) X(force_plate_left_frozen) X(force_plate_left_not_finite)      \
  X(force_plate_left_out_of_range)                                                         \
  X(force_plate_right_stale) X(force_plate_right_frozen) X(force_plate_right_not_finite)   \
  X(force_plate_right_out_of_range)                                                        \
  X(walker_stale)                                                                          \
  X(walker_left_frozen) X(walker_left_not_finite) X(walker_left_out_of_range)              \
  X(walker_right_frozen) X(walker_right_not_finite) X(walker_right_out_of_range)           \
  X(joint_sensors_stale) X(joint_sensors_frozen) X(joint_sensors_not_finite)               \
  X(joint_sensors_out_of_range)                                                            \
  X(actuator_stale) X(actuator_fault)                                                      \
  X(stimulator_status_stale)                                                               \
  /* plausibility while standing */                                                        \
  X(load_mismatch) X(force_plate_left_unloaded) X(force_plate_right_unloaded)              \
  X(cop_outside_bos) X(walker_force_high)                                                  \
  /* stimulator output */                                                                  \
  X(stimulator_device_error) X(stimulator_link_lost) X(stimulator_channel_error)          \
  X(stimulator_readback_mismatch)                                                          \
  /* loop and controller */                                                                \
  X(loop_overrun) X(watchdog_expired) X(controller_fault) X(profile_changed)               \
  /* the interlock and its independent re-check */                                         \
  X(interlock_clamped) X(invariant_violated)                                               \
  /* session */                                                                            \
  X(standing_time_warning) X(standing_time_exceeded)                                       \
  X(estop_input) /* e-stop input, independent of the console */

#define STANCE_SAFETY_FLAG_ENUM(name) name,
enum class FlagId : std::uint8_t { STANCE_SAFETY_FLAGS(STANCE_SAFETY_FLAG_ENUM) count };
#undef STANCE_SAFETY_FLAG_ENUM

constexpr std::size_t kFlagCount = static_cast<std::size_t>(FlagId::count);
std::string_view to_string(FlagId id);
std::optional<FlagId> parse_flag_id(std::string_view s);
constexpr FlagId flag_at(std::size_t i) { return static_cast<FlagId>(i); }

struct Flag {
  bool raised = false;
  std::string why;
  Nanos since = 0;
};

struct SafetyFlags {
  std::array<Flag, kFlagCount> flags{};
  Flag& operator[](FlagId id) { return flags[static_cast<std::size_t>(id)]; }
  const Flag& operator[](FlagId id) const { return flags[static_cast<std::size_t>(id)]; }
  bool any_raised() const;
  // Raise (keeping the first `since`) or lower a flag.
  void set(FlagId id, bool raised, Nanos now, std::string why = {});
  void lower(FlagId id) {
    if ((*this)[id].raised) (*this)[id] = Flag{};
  }
  // The checks' form: raise with the reason `why()` gives the first time, keep the flag (its
  // first reason and `since`) while `raised` stays true, lower it when false. The reason is
  // built only when the flag rises, so a steady tick builds no strings.
  template <class Why>
  void update(FlagId id, bool raised, Nanos now, Why&& why) {
    Flag& f = (*this)[id];
    if (!raised) {
      lower(id);
      return;
    }
    if (f.raised) return;
    f.raised = true;
    f.since = now;
    f.why = why();
  }
  // The raised flags' names joined by ';' ("" when healthy), for recordings. Reuses `out`'s
  // capacity, so a steady loop allocates nothing.
  void active_list(std::string& out) const;
  std::string active_list() const;
};

}  // namespace stance::safety
