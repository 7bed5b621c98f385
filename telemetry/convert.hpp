#pragma once
// From the controller's plain data (app::TickRecord, states::Decision/Event, config::Profile)
// to the DDS types of telemetry/idl/Telemetry.idl. The to_msg() overloads that fill an
// existing message reuse its storage, so the publisher thread does not allocate per sample.
// Strings longer than the IDL bound are truncated (fixed_string); sequences that would exceed
// theirs are rejected up front by check_profile_fits().
#include <cstdint>
#include <string>

#include "app/tick_record.hpp"
#include "config/profile.hpp"
#include "states/types.hpp"
#include "telemetry/idl/TelemetryPubSubTypes.h"

namespace stance::telemetry {

// Bounds of the IDL sequences (keep in step with telemetry/idl/Telemetry.idl).
constexpr std::size_t kMaxChannels = 64;
constexpr std::size_t kMaxPostures = 16;
constexpr std::size_t kMaxPolygonVertices = 64;
constexpr std::size_t kMaxActiveFlags = 32;

// Throws std::invalid_argument naming the count and the bound when the profile has more
// muscles, postures or base-of-support vertices than the IDL carries.
void check_profile_fits(const config::Profile& profile);

// What changes the published supervisor state (everything but time).
struct StateSnapshot {
  states::State state = states::State::sit;
  Nanos since = 0;
  bool ramp = false;
  states::RampKind ramp_kind = states::RampKind::none;
  safety::FaultAction action = safety::FaultAction::none;
  std::size_t posture = 0;
  bool feedback_on = false;
  states::Reason why;
  Nanos t = 0;  // the tick that produced it (not compared)

  static StateSnapshot of(const states::Decision& d, Nanos t);
  bool same_as(const states::Decision& d) const;  // every field but t equal
};

// Names of what is raised this tick: the raised safety flags (TickRecord::active_flags, as
// safety::SafetyFlags names them), then in a fixed order "ramp", "feedback_on",
// "closed_loop", "cop_invalid", "clamped", "pull", and the fault action if not "none" (e.g.
// "hold_baseline"). At most kMaxActiveFlags. A monitor filters on these names.
void active_flags(const app::TickRecord& rec, std::vector<eprosima::fastrtps::fixed_string<32>>& out);

// rec.applied_pw_us labels channels in profile order; amplitudes are each muscle's configured
// constant (design.md: "Amplitude per channel is the configured constant").
void to_msg(const app::TickRecord& rec, const config::Profile& profile, msg::Telemetry& out);
void to_msg(const StateSnapshot& s, const config::Profile& profile, msg::SupervisorState& out);
void to_msg(const states::Event& e, msg::Event& out);
msg::Profile to_msg(const config::Profile& p, double telemetry_rate_hz);
// The per-tick part of the display (seed 001 Fig. 2c): what the loop hands over at the display
// rate. Plain and small, so the loop copies it without allocating.
struct DisplayTick {
  Nanos t = 0;
  std::uint64_t tick = 0;
  states::State state = states::State::sit;
  Vec2 target_mm{};
  bool cop_valid = false;
  Vec2 cop_mm{};
  static DisplayTick of(const app::TickRecord& rec);
};

// The display's fixed geometry (base of support, posture targets) from the profile; the
// per-tick fields (state, target, CoP) from a DisplayTick.
void fill_display_geometry(const config::Profile& p, msg::DisplayState& out);
void fill_display_tick(const DisplayTick& d, msg::DisplayState& out);

}  // namespace stance::telemetry
