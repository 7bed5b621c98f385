#include "app/trial_command.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cstdio>
#include <memory>

#include "app/sim_session.hpp"
#include "app/trial_runner.hpp"
#include "config/load.hpp"
#include "protocol/report_format.hpp"

namespace stance::app {

int run_trial_command(const TrialCommandOptions& o) {
  const config::Profile profile = config::load_profile_by_name(o.subject, o.limits_file);
  for (const std::string& p : o.postures) {
    if (profile.find_posture(p) == nullptr) {
      std::string known;
      for (const config::Posture& k : profile.postures) known += (known.empty() ? "" : ", ") + k.name;
      std::fprintf(stderr, "error: --postures: '%s' is not a posture of %s (known: %s)\n",
                   p.c_str(), profile.subject.name.c_str(), known.c_str());
      return 2;
    }
  }
  protocol::PlanOptions plan_options;
  plan_options.postures = o.postures;
  plan_options.trials_per_condition = o.trials;
  const protocol::ProtocolPlan plan = protocol::make_plan(profile.pulls, o.seed, plan_options);

  const SessionFactory factory = [&](protocol::Condition condition, std::uint64_t seed) {
    sim::SimOptions sim_options;
    sim_options.seed = seed;
    sim_options.model = o.model;
    LoopOptions loop_options;
    loop_options.stimulation = condition == protocol::Condition::feedback
                                   ? StimulationMode::feedback
                                   : StimulationMode::baseline;
    loop_options.gain_scale = o.gain_scale;
    return std::make_unique<SimSession>(profile, sim_options, loop_options);
  };

  const auto wall_start = std::chrono::steady_clock::now();
  const ProtocolResult result = run_protocol(
      profile, plan, factory, {}, [&](const std::string& line) {
        if (!o.quiet) std::fprintf(stderr, "%s\n", line.c_str());
      });
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();

  const std::vector<protocol::Comparison> comparisons = protocol::compare(result.record);
  std::printf("Subject %s, model %s, seed %llu, gain scale %g: %zu cycles, %zu unsettled pulls\n",
              profile.subject.name.c_str(), std::string(sim::to_string(o.model)).c_str(),
              static_cast<unsigned long long>(o.seed), o.gain_scale, result.record.cycles.size(),
              result.record.unsettled.size());
  std::printf("%s", protocol::format_table4(result.record, comparisons).c_str());
  std::size_t falls = 0;
  for (const TrialQuiet& t : result.trials) falls += t.fell ? 1 : 0;
  std::printf("%zu trials, %zu falls; %.0f s simulated in %.2f s wall (%.0fx real time)\n",
              result.trials.size(), falls, result.simulated_s, wall_s,
              wall_s > 0 ? result.simulated_s / wall_s : 0.0);

  if (!o.csv_file.empty()) protocol::write_text_file(o.csv_file, protocol::cycles_csv(result.record));
  if (!o.json_file.empty()) {
    nlohmann::ordered_json j = protocol::to_json(result.record, comparisons);
    j["model"] = std::string(sim::to_string(o.model));
    j["seed"] = o.seed;
    j["gain_scale"] = o.gain_scale;
    nlohmann::ordered_json trials = nlohmann::ordered_json::array();
    for (const TrialQuiet& t : result.trials) {
      trials.push_back({{"posture", t.posture},
                        {"controller", std::string(protocol::to_string(t.condition))},
                        {"trial", t.trial},
                        {"quiet_cop_rms_mm", t.quiet_cop_rms_mm},
                        {"fell", t.fell},
                        {"off_target_pulls", t.off_target_pulls}});
    }
    j["trials"] = trials;
    protocol::write_text_file(o.json_file, j.dump(2) + "\n");
  }
  return 0;
}

}  // namespace stance::app
