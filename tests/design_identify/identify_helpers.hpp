#pragma once
// Simulated recordings for the identify tests: a session run through the whole control loop
// (tests/app/session_helpers.hpp), its rows as identify reads them.
#include <string>
#include <vector>

#include "app/recorder.hpp"
#include "tests/app/session_helpers.hpp"
#include "config/load.hpp"
#include "design/identify/recorded_session.hpp"
#include "states/types.hpp"

namespace stance::design::identify::testing {

inline const config::Profile& s1() {
  static const config::Profile p = config::load_profile_by_name("S1");
  return p;
}

// Stand, then one pull per direction 5 s apart (seed 001 §2.6.2 spacing), feedback on (the
// controlled muscles' PWs move, which is what excites their strengths), then quiet standing.
inline std::string identification_script() {
  return "0.5 stand\n"
         "7 pull FO\n"
         "12 pull RI\n"
         "17 pull BA\n"
         "22 pull LE\n";
}
inline constexpr double kIdentificationLengthS = 27.0;

inline RecordedColumns columns_of(const std::vector<app::TickRecord>& ticks,
                                  const config::Profile& profile) {
  RecordedColumns c;
  c.file = "in-memory recording";
  c.pw_us.resize(profile.muscles.size());
  for (const app::TickRecord& r : ticks) {
    c.t_s.push_back(to_seconds(r.t));
    c.state.emplace_back(states::to_string(r.state));
    c.ramp.push_back(r.ramp ? 1.0 : 0.0);
    c.target_x_mm.push_back(r.target_mm.x);
    c.target_y_mm.push_back(r.target_mm.y);
    c.walker_x_n.push_back(r.walker_n.x);
    c.walker_y_n.push_back(r.walker_n.y);
    c.cop_x_mm.push_back(r.cop_mm.x);
    c.cop_y_mm.push_back(r.cop_mm.y);
    c.pull_n.push_back(r.pull_n);
    c.pull_dir.emplace_back(r.pull_dir ? std::string(to_string(*r.pull_dir)) : std::string());
    for (std::size_t m = 0; m < profile.muscles.size(); ++m) c.pw_us[m].push_back(r.applied_pw_us[m]);
  }
  return c;
}

inline std::vector<app::TickRecord> record_session(const config::Profile& profile,
                                                   const sim::SimOptions& options) {
  const auto script = app::parse_command_script(identification_script(), "identification");
  return app::testing::run_script(profile, script, kIdentificationLengthS, options,
                                  app::testing::loop_options(app::StimulationMode::feedback))
      .ticks;
}

}  // namespace stance::design::identify::testing
