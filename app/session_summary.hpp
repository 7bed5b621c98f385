#pragma once
// The --summary-json of a session: whether the subject stayed up, quiet-standing sway and the
// peaks. Quiet standing is the standing time after the sit-to-stand ramp has finished (plus a
// settling allowance) and before the first pull.
#include <optional>
#include <string>
#include <vector>

#include "app/tick_record.hpp"
#include "app/tick_timing.hpp"
#include "sim/subject.hpp"

namespace stance::app {

struct SessionSummary {
  bool stayed_upright = true;
  std::optional<double> fell_at_s;
  std::string fall_reason;
  double cop_rms_mm = 0.0;   // RMS of the resultant CoP deviation from its quiet mean
  double peak_cop_mm = 0.0;  // largest resultant deviation from that mean while standing
  double peak_walker_n = 0.0;  // largest walker force magnitude while standing
  double quiet_s = 0.0;      // length of the quiet-standing window used
  std::size_t pulls = 0;
  std::size_t clamped_ticks = 0;
  double duration_s = 0.0;
  std::string final_state;
  // The simulated subject that ran (--model); none on hardware (--drivers can).
  std::optional<sim::SubjectModel> model;
  // Paced runs only (lock-step has no deadlines): how late the ticks started and how long
  // their work took, in microseconds, and the loop's SCHED_FIFO priority (0: time-shared).
  struct Timing {
    std::uint64_t ticks = 0;
    int rt_priority = 0;
    double late_p50_us = 0, late_p99_us = 0, late_p999_us = 0, late_max_us = 0;
    double took_p50_us = 0, took_p99_us = 0, took_max_us = 0;
    std::uint64_t late_by_a_period = 0, overran = 0;
  };
  std::optional<Timing> timing;
};

SessionSummary::Timing summarize(const TickTiming& t, int rt_priority);

class SummaryBuilder {
 public:
  explicit SummaryBuilder(double settle_allowance_s = 2.0) : settle_s_(settle_allowance_s) {}
  void add(const TickRecord& r);
  void set_fall(std::optional<double> fell_at_s, std::string reason);
  SessionSummary finish() const;

 private:
  struct Sample {
    double t_s;
    Vec2 cop_mm;
    double walker_n;
    bool quiet;
  };
  double settle_s_;
  std::vector<Sample> standing_;
  std::optional<double> ramp_done_at_s_;
  std::optional<double> first_pull_at_s_;
  bool pulling_ = false;
  SessionSummary partial_;
};

std::string to_json(const SessionSummary& s);

}  // namespace stance::app
