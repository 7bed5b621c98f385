#include "telemetry/monitor_stats.hpp"

namespace stance::telemetry {

void SequenceTracker::add(std::uint64_t seq) {
  ++received_;
  if (!last_) {
    first_ = seq;
    last_ = seq;
    return;
  }
  if (seq <= *last_) {
    ++out_of_order_;
    return;
  }
  lost_ += seq - *last_ - 1;
  last_ = seq;
}

double SequenceTracker::loss_fraction() const {
  const std::uint64_t expected = received_ + lost_;
  return expected == 0 ? 0.0 : static_cast<double>(lost_) / static_cast<double>(expected);
}

nlohmann::json SequenceTracker::to_json() const {
  nlohmann::json j;
  j["received"] = received_;
  j["lost"] = lost_;
  j["out_of_order"] = out_of_order_;
  j["loss_pct"] = 100.0 * loss_fraction();
  j["first_seq"] = first_ ? nlohmann::json(*first_) : nlohmann::json(nullptr);
  j["last_seq"] = last_ ? nlohmann::json(*last_) : nlohmann::json(nullptr);
  return j;
}

nlohmann::json MonitorSummary::to_json() const {
  nlohmann::json j;
  j["telemetry"] = telemetry.to_json();
  j["state"] = states.to_json();
  j["events"] = events.to_json();
  j["publisher_dropped"] = publisher_dropped;
  j["display_received"] = display_received;
  j["frames_received"] = frames_received;
  j["faults"] = faults;
  j["profile_received"] = profile_received;
  j["profile_subject"] = profile_subject;
  j["profile_muscles"] = profile_muscles;
  j["last_state"] = last_state;
  j["state_history"] = state_history;
  j["event_commands"] = event_commands;
  j["duration_s"] = duration_s;
  j["interrupted"] = interrupted;
  return j;
}

}  // namespace stance::telemetry
