#pragma once
// What stance-monitor counts: samples received per topic and samples lost, from gaps in each
// topic's `seq` (every stance writer numbers its samples 1, 2, 3, ...). Pure: fed samples,
// no DDS, so the counting is tested on its own.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace stance::telemetry {

class SequenceTracker {
 public:
  // A sample numbered `seq`. The first one sets the baseline (a monitor that joins late has
  // not lost what came before it); after that every skipped number is a lost sample, and a
  // number not above the last is counted as out of order (and not as lost).
  void add(std::uint64_t seq);

  std::uint64_t received() const { return received_; }
  std::uint64_t lost() const { return lost_; }
  std::uint64_t out_of_order() const { return out_of_order_; }
  std::optional<std::uint64_t> first() const { return first_; }
  std::optional<std::uint64_t> last() const { return last_; }
  // lost / (received + lost); 0 with nothing received.
  double loss_fraction() const;
  nlohmann::json to_json() const;

 private:
  std::uint64_t received_ = 0;
  std::uint64_t lost_ = 0;
  std::uint64_t out_of_order_ = 0;
  std::optional<std::uint64_t> first_;
  std::optional<std::uint64_t> last_;
};

// Everything the monitor reports at the end, also as one JSON line for scripts and tests.
struct MonitorSummary {
  SequenceTracker telemetry;
  SequenceTracker states;
  SequenceTracker events;
  std::uint64_t publisher_dropped = 0;  // Telemetry.dropped of the newest sample
  std::uint64_t display_received = 0;
  std::uint64_t frames_received = 0;
  std::uint64_t faults = 0;             // fault_raised events and entries into "fault"
  bool profile_received = false;
  std::string profile_subject;
  std::size_t profile_muscles = 0;
  std::string last_state;                // newest rt/stance/state
  std::vector<std::string> state_history;  // the states received, repeats collapsed
  std::vector<std::string> event_commands;  // command text of each event that had one (first 1000)
  double duration_s = 0.0;
  bool interrupted = false;              // ended by SIGINT/SIGTERM

  nlohmann::json to_json() const;
};

}  // namespace stance::telemetry
