#include "design/calibrate/calibrate_command.hpp"

#include <algorithm>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "app/model_option.hpp"
#include "config/load.hpp"
#include "config/model_bounds.hpp"
#include "config/write_profile.hpp"
#include "design/calibrate/baseline_calibration.hpp"
#include "design/provenance_text.hpp"

namespace stance::design {
namespace {

struct CalibrateOptions {
  std::string subject;
  std::string limits;
  std::string out;
  std::vector<std::string> postures;
  std::vector<std::string> groups;
  std::vector<std::uint64_t> seeds{101, 102};
  double step = 0.05;
  bool no_pairs = false;
  bool quiet = false;
  std::optional<sim::SubjectModel> model;  // --model; not given: two-plane
};

std::string describe(const PostureStanding& r) {
  return fmt::format("{} (seed {}): {}", r.posture, r.seed,
                     r.passed ? fmt::format("stands, CoP {:.1f} mm from target, walker {:.1f} % BW",
                                            r.cop_error_mm, 100.0 * r.walker_fraction_bw)
                              : r.why);
}

std::vector<std::string> lines_of(const std::vector<PostureStanding>& rs) {
  std::vector<std::string> out;
  for (const PostureStanding& r : rs) out.push_back(describe(r));
  return out;
}

int run(const CalibrateOptions& o, const CommandContext& context) {
  config::Profile profile;
  config::ModelBounds bounds;
  CalibrationOptions c;
  try {
    profile = config::load_profile_by_name(o.subject, o.limits);
    bounds = config::load_model_bounds(
        config::resolve_model_bounds_path(config::resolve_profile_path(o.subject)));
    for (const std::string& p : o.postures) {
      if (profile.find_posture(p) == nullptr) {
        throw std::invalid_argument("--postures: '" + p + "' is not a posture of " +
                                    profile.subject.name);
      }
    }
    for (const std::string& g : o.groups) {
      const bool known = std::any_of(profile.muscles.begin(), profile.muscles.end(),
                                     [&](const config::Muscle& m) { return group_of(m.name) == g; });
      if (!known) {
        throw std::invalid_argument("--groups: no muscle of " + profile.subject.name +
                                    " is in group '" + g + "'");
      }
    }
    if (!(o.step > 0.0 && o.step <= 0.5)) throw std::invalid_argument("--step must be in (0, 0.5]");
    if (o.seeds.empty()) throw std::invalid_argument("--seeds: at least one seed");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "calibrate-baseline refused; nothing was written:\n%s\n", e.what());
    return 2;
  }
  // The search range is the tightest strength bound over the groups that may be scaled.
  c.scale_min = bounds.strength_scale.min;
  c.scale_max = bounds.strength_scale.max;
  for (const config::Muscle& m : profile.muscles) {
    if (!o.groups.empty() &&
        std::find(o.groups.begin(), o.groups.end(), group_of(m.name)) == o.groups.end()) {
      continue;
    }
    const config::ModelBound& b = bounds.strength_bound(m.name);
    c.scale_min = std::max(c.scale_min, b.min);
    c.scale_max = std::min(c.scale_max, b.max);
  }
  c.step = o.step;
  c.groups = o.groups;
  c.try_pairs = !o.no_pairs;
  c.standing.seeds = o.seeds;
  c.standing.model = o.model.value_or(sim::SubjectModel::two_plane);
  if (!o.quiet) c.progress = [](const std::string& s) { std::fprintf(stderr, "  %s\n", s.c_str()); };

  CalibrationResult r;
  try {
    r = calibrate_baseline(profile, o.postures, c);
  } catch (const config::ConfigError& e) {  // a profile the chosen subject cannot be built from
    std::fprintf(stderr, "calibrate-baseline refused; nothing was written:\n%s\n", e.what());
    return 2;
  } catch (const std::invalid_argument& e) {  // e.g. a --model this build cannot simulate
    std::fprintf(stderr, "calibrate-baseline refused; nothing was written:\n%s\n", e.what());
    return 2;
  }
  std::printf("Before (strength scale 1):\n");
  for (const std::string& l : lines_of(r.before)) std::printf("  %s\n", l.c_str());
  if (!r.needed) {
    std::printf("%s stands at every posture on its baseline: nothing to calibrate, nothing written\n",
                profile.subject.name.c_str());
    return 0;
  }
  if (!r.found) {
    std::fprintf(stderr,
                 "no single group%s of %s at a strength scale in [%g, %g] makes it stand at every "
                 "posture on its baseline; nothing was written (%zu checks)\n",
                 c.try_pairs ? " or pair of groups" : "", profile.subject.name.c_str(), c.scale_min,
                 c.scale_max, r.evaluations);
    return 1;
  }
  std::string scaled;
  for (const std::string& g : r.groups) scaled += (scaled.empty() ? "" : ", ") + g;
  std::printf("After (%s x %g):\n", scaled.c_str(), r.scale);
  for (const std::string& l : lines_of(r.after)) std::printf("  %s\n", l.c_str());

  config::ProfileOverrides overrides;
  for (const config::Muscle& m : profile.muscles) {
    if (std::find(r.groups.begin(), r.groups.end(), group_of(m.name)) != r.groups.end()) {
      overrides.strength_scales.emplace_back(m.name, r.scale);
    }
  }
  config::Provenance prov;
  prov.entries = {
      {"tool", toml_string("stance-design calibrate-baseline")},
      {"method", toml_string("baseline-only: fewest muscle groups, common strength scale closest "
                             "to 1, such that the subject stands at every posture's target on "
                             "its open-loop baseline (no feedback trial run)")},
      {"evidence", toml_string("seed 001 (001_33ff92f7b248e535.txt) §2.6.1: both subjects stood "
                               "in all four postures with their baseline stimulation")},
      {"calibrated_groups", toml_string_array(r.groups)},
      {"strength_scale", toml_number(r.scale)},
      {"model", toml_string(std::string(sim::to_string(c.standing.model)))},
      {"checks_run", toml_number(static_cast<double>(r.evaluations))},
      {"before", toml_string_array(lines_of(r.before))},
      {"after", toml_string_array(lines_of(r.after))},
      {"date", toml_string(utc_now_iso8601())},
      {"command_line", toml_string(context.command_line)},
  };
  try {
    config::write_profile(profile, overrides, prov, o.out);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "calibrate-baseline: %s; nothing was written\n", e.what());
    return 2;
  }
  std::printf("wrote %s\n", o.out.c_str());
  return 0;
}

}  // namespace

void register_calibrate_command(CLI::App& app, CommandContext& context) {
  auto o = std::make_shared<CalibrateOptions>();
  CLI::App* cmd = app.add_subcommand(
      "calibrate-baseline",
      "Scale the fewest muscle groups' strength, as close to 1 as will do, until the simulated "
      "subject stands at every posture on its baseline stimulation (issue 12 §4); writes the "
      "calibrated profile with [provenance]");
  cmd->add_option("--subject", o->subject, "Profile name or path")->required();
  cmd->add_option("--limits", o->limits, "Site limits file");
  cmd->add_option("--out", o->out, "Calibrated profile to write")->required();
  cmd->add_option("--postures", o->postures, "Postures to check (default: all of the profile's)")
      ->delimiter(',');
  cmd->add_option("--groups", o->groups,
                  "Muscle groups that may be scaled, e.g. gs,ta (default: every group the "
                  "profile stimulates at baseline)")
      ->delimiter(',');
  cmd->add_option("--seeds", o->seeds, "Noise seeds of the simulated subject; one run each")
      ->delimiter(',');
  cmd->add_option("--step", o->step, "Step of the scales tried: 1 +- step, 1 +- 2 step, ...");
  cmd->add_flag("--no-pairs", o->no_pairs, "Do not try pairs of groups when no single one does");
  cmd->add_flag("--quiet", o->quiet, "No progress lines");
  app::add_model_option(*cmd, o->model, "; every check");
  cmd->callback([o, &context] { context.exit_code = run(*o, context); });
}

}  // namespace stance::design
