#include "design/identify/identify_command.hpp"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <chrono>
#include <cstdio>
#include <ctime>
#include <memory>

#include "app/recording_file.hpp"
#include "config/identity_hash.hpp"
#include "config/load.hpp"
#include "config/model_bounds.hpp"
#include "config/write_profile.hpp"
#include "design/identify/identification.hpp"

namespace stance::design::identify {

namespace {

std::string toml_string(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out.push_back('\\');
    if (c == '\n') {
      out += "\\n";
      continue;
    }
    out.push_back(c);
  }
  return out + "\"";
}

std::string toml_number(double v) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  if (std::isnan(v)) return "nan";
  std::string s = fmt::format("{}", v);
  if (s.find_first_of(".eE") == std::string::npos) s += ".0";
  return s;
}

std::string utc_now() {
  const std::time_t t = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

std::string key_of(const std::string& name) {  // provenance keys without dots
  std::string k = name;
  for (char& c : k) {
    if (c == '.') c = '_';
  }
  return k;
}

std::string command_line(const IdentifyCommandOptions& o) {
  std::string s = "stance-design identify --subject " + o.subject + " --record " + o.record +
                  " --out " + o.out + " --fit " + o.fit;
  if (o.seed) s += " --seed " + std::to_string(*o.seed);
  return s;
}

void print(const Identification& id) {
  std::printf("%-46s %12s %12s  %-27s %s\n", "parameter", "start", "estimate", "95 % CI", "");
  for (const ParameterEstimate& e : id.estimates) {
    std::printf("%-46s %12.5g %12.5g  [%11.5g, %11.5g]  %s\n", e.name.c_str(), e.initial, e.estimate,
                e.lower_95, e.upper_95,
                e.determined ? "determined" : ("NOT DETERMINED (kept " + fmt::format("{:g}", e.initial) +
                                               "): " + e.why_not).c_str());
  }
  for (const std::string& n : id.choice.notes) std::printf("%s\n", n.c_str());
  std::printf("fit error (RMS, %% of the recording's range over the fitted rows), start -> fitted:\n");
  for (std::size_t s = 0; s < id.fitted_errors.size(); ++s) {
    const SignalError& a = id.initial_errors[s];
    const SignalError& b = id.fitted_errors[s];
    std::printf("  %-11s %9.4g (%5.1f %%) -> %9.4g (%5.1f %%) of range %.4g\n", b.name.c_str(), a.rms,
                a.pct_of_range, b.rms, b.pct_of_range, b.range);
  }
  std::printf("%llu simulations in %.1f s (%.1f simulations/s), %d least-squares iterations\n",
              static_cast<unsigned long long>(id.simulations), id.seconds,
              static_cast<double>(id.simulations) / std::max(id.seconds, 1e-9), id.fit.iterations);
}

config::Provenance provenance_of(const Identification& id, const app::Recording& recording,
                                 const IdentifyCommandOptions& o) {
  config::Provenance p;
  const auto add = [&](const std::string& k, const std::string& v) { p.entries.emplace_back(k, v); };
  add("tool", toml_string("stance-design identify"));
  add("date", toml_string(utc_now()));
  add("command_line", toml_string(command_line(o)));
  add("recording", toml_string(recording.file().string()));
  add("recording_sha256", toml_string(recording.sha256()));
  add("recording_identity_hash", toml_string(recording.sidecar().identity_hash));
  std::string fitted = "[", undetermined = "[";
  for (const ParameterEstimate& e : id.estimates) {
    std::string& list = e.determined ? fitted : undetermined;
    if (list.size() > 1) list += ", ";
    list += toml_string(e.name);
  }
  add("fitted", fitted + "]");
  add("undetermined", undetermined + "]");
  for (const ParameterEstimate& e : id.estimates) {
    // [estimate, lower 95 %, upper 95 %]
    add("ci95_" + key_of(e.name), "[" + toml_number(e.estimate) + ", " + toml_number(e.lower_95) + ", " +
                                      toml_number(e.upper_95) + "]");
  }
  for (const SignalError& s : id.fitted_errors) {
    add("fit_rms_" + s.name, toml_number(s.rms));
    add("fit_pct_of_range_" + s.name, toml_number(s.pct_of_range));
  }
  add("simulations", std::to_string(id.simulations));
  return p;
}

}  // namespace

int run_identify_command(const IdentifyCommandOptions& o) {
  try {
    const config::Profile subject = config::load_profile_by_name(o.subject);
    const FitSelection selection = parse_fit_selection(o.fit);
    const app::Recording recording = app::Recording::load(o.record);
    // The replay (replay.cpp) runs sim::World, rung 1: a recording of another rung's subject
    // would be fitted with the wrong body.
    if (recording.sidecar().model && *recording.sidecar().model != sim::SubjectModel::two_plane) {
      throw IdentifyError(fmt::format(
          "{}: recorded on the simulated subject model {} (its sidecar's \"model\"); identify "
          "replays on the two-plane subject (rung 1) only",
          o.record, sim::to_string(*recording.sidecar().model)));
    }
    const std::string identity = config::identity_hash(subject);
    if (recording.sidecar().identity_hash != identity) {
      throw IdentifyError(fmt::format(
          "{}: recording of subject {} (identity {}), not {} (identity {})", o.record,
          recording.sidecar().subject, recording.sidecar().identity_hash, subject.subject.name, identity));
    }
    const RecordedSession session = analyse(read_columns(recording, subject), subject);
    const config::ModelBounds bounds =
        config::load_model_bounds(config::resolve_model_bounds_path(subject.source_file));
    ReplayOptions replay;
    replay.postural_noise_seed = o.seed;
    const Identification id = identify(session, subject, selection, bounds, replay);
    print(id);

    config::ProfileOverrides overrides;
    if (selection.ue) overrides.upper_extremity = id.fitted.upper_extremity;
    for (const ParameterEstimate& e : id.estimates) {
      if (!e.determined || e.name.rfind("strength_scale.", 0) != 0) continue;
      for (const config::Muscle& m : id.fitted.muscles) {
        if ("strength_scale." + muscle_group_of(m.name) == e.name) {
          overrides.strength_scales.emplace_back(m.name, m.strength_scale);
        }
      }
    }
    config::write_profile(subject, overrides, provenance_of(id, recording, o), o.out);
    std::printf("wrote %s\n", o.out.c_str());
    return 0;
  } catch (const IdentifyError& e) {
    std::fprintf(stderr, "stance-design identify: %s; nothing written\n", e.what());
  } catch (const app::RecordingError& e) {
    std::fprintf(stderr, "stance-design identify: %s; nothing written\n", e.what());
  } catch (const config::ConfigError& e) {
    std::fprintf(stderr, "stance-design identify: %s; nothing written\n", e.what());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "stance-design identify: %s; nothing written\n", e.what());
    return 1;
  }
  return 2;
}

void register_identify_command(CLI::App& app) {
  auto options = std::make_shared<IdentifyCommandOptions>();
  auto seed = std::make_shared<std::uint64_t>(0);
  CLI::App* cmd = app.add_subcommand(
      "identify",
      "Fit the simulated subject's arms (UE model) and muscle strengths to one --record session; "
      "writes a complete profile with [provenance]. The replay runs the two-plane subject "
      "(rung 1) only: a recording whose sidecar says model 3d is refused");
  cmd->add_option("--subject", options->subject, "Subject profile (name or path) the recording is of")
      ->required();
  cmd->add_option("--record", options->record, "Recording (SESSION.csv with SESSION.csv.json)")->required();
  cmd->add_option("--out", options->out, "Fitted profile to write (TOML)")->required();
  cmd->add_option("--fit", options->fit, "What to fit: ue, strength, strength.<group> (comma-separated)")
      ->capture_default_str();
  CLI::Option* seed_opt =
      cmd->add_option("--seed", *seed, "Postural noise in the replay on this seed (default: off)");
  cmd->callback([options, seed, seed_opt] {
    if (seed_opt->count() > 0) options->seed = *seed;
    const int code = run_identify_command(*options);
    if (code != 0) throw CLI::RuntimeError(code);
  });
}

}  // namespace stance::design::identify
