#include "config/muscles.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <regex>
#include <string>

namespace stance::config::detail {

RecruitmentDefault default_recruitment(Electrode e) {
  // Neither seed gives a recruitment curve (they are measured per subject in clinic), so these
  // are representative starting points for the simulated subject, to be replaced by measured
  // values in a real profile:
  // - intramuscular / epimysial at constant 20 mA: pulse-width-modulated recruitment starts at
  //   roughly 10-30 us and saturates at roughly 150-250 us (Crago, Peckham & Thrope 1980, IEEE
  //   TBME 27(12):679, PW recruitment with intramuscular electrodes); seed 001 §2.1's 0-250 us
  //   range and Table 2's many 250 us maxima are consistent with saturation near 200 us.
  // - nerve cuff: the contacts sit on the nerve, so a lower threshold at only 1-2 mA (Fisher et
  //   al. 2009, seed 001 ref [13], selective femoral-nerve spiral cuffs); we take 10-150 us.
  // - surface at fixed 100 mA: skin and fat attenuate the field, so threshold is higher and
  //   saturation needs the full 250 us the seed's surface channels are allowed (§2.1).
  switch (e) {
    case Electrode::intramuscular: return {20, 200};
    case Electrode::epimysial: return {20, 200};
    case Electrode::nerve_cuff: return {10, 150};
    case Electrode::surface: return {50, 250};
  }
  return {20, 200};
}

std::string muscle_path(const Muscle& m, std::size_t index) {
  return m.name.empty() ? "muscle[" + std::to_string(index) + "]" : "muscle[" + m.name + "]";
}

namespace {

// Abbreviations of seed 001 Table 2 (design.md: va = vasti).
const std::string kAbbreviations = "gs|ta|va|vl|am|gx|sm|le|te|rf|gm|ab|ip|tf|sa|ql";

// <r|l>_<abbrev>[_<n>]
const std::regex& name_pattern() {
  static const std::regex re("^([rl])_(" + kAbbreviations + ")(_([1-9][0-9]?))?$");
  return re;
}

constexpr int kMaxChannel = 64;  // sanity only: the seed-001 systems have 16 + 8 channels

std::optional<Electrode> parse_electrode(const std::string& s) {
  if (s == "intramuscular") return Electrode::intramuscular;
  if (s == "epimysial") return Electrode::epimysial;
  if (s == "nerve_cuff") return Electrode::nerve_cuff;
  if (s == "surface") return Electrode::surface;
  return std::nullopt;
}

// What of one [[muscle]] read cleanly; cross-field rules only run on clean values so one
// mistake is reported once.
struct Read {
  Muscle m;
  bool function_ok = false, electrode_ok = false;
  bool p_norm_ok = false, p_max_ok = false, amplitude_ok = false;
};

bool check_pw(TableReader& r, const char* key, int pw, const SiteLimits& limits) {
  if (pw < 0) {
    r.problem(key, render(pw), "a pulse width cannot be negative");
    return false;
  }
  if (pw > limits.hardware_pw_max_us) {
    r.problem(key, render(pw),
              "above the hardware maximum pulse width " + render(limits.hardware_pw_max_us) +
                  " us (hardware_pw_max_us, " + limits.source_file + ")");
    return false;
  }
  return true;
}

void read_function_and_plane(TableReader& r, Read& out) {
  if (auto f = r.string("function", Need::required)) {
    if (*f == "postural") {
      out.m.function = MuscleFunction::postural;
      out.function_ok = true;
    } else if (*f == "controlled") {
      out.m.function = MuscleFunction::controlled;
      out.function_ok = true;
    } else {
      r.problem("function", "\"" + *f + "\"", "must be \"postural\" or \"controlled\"");
    }
  }
  const auto plane = r.string("plane", Need::optional);
  const auto direction = r.integer("direction", Need::optional);
  if (!out.function_ok) return;
  if (out.m.function == MuscleFunction::postural) {
    // Postural muscles hold their baseline and are never modulated (seed 001 §2.2).
    if (r.has("plane")) r.problem("plane", render(*r.node("plane")),
                                  "a postural muscle has no plane (only controlled muscles are modulated)");
    if (r.has("direction")) r.problem("direction", render(*r.node("direction")),
                                      "a postural muscle has no direction (only controlled muscles are modulated)");
    return;
  }
  if (!r.has("plane")) {
    r.problem("plane", kMissing, "a controlled muscle needs plane = \"ap\" or \"ml\"");
  } else if (plane) {
    if (*plane == "ap") out.m.plane = Plane::ap;
    else if (*plane == "ml") out.m.plane = Plane::ml;
    else r.problem("plane", "\"" + *plane + "\"", "must be \"ap\" or \"ml\"");
  }
  if (!r.has("direction")) {
    r.problem("direction", kMissing, "a controlled muscle needs direction = +1 or -1 (design.md table)");
  } else if (direction) {
    if (*direction == 1 || *direction == -1) out.m.direction = *direction;
    else r.problem("direction", render(*direction), "must be +1 or -1");
  }
}

void read_pulse_widths(TableReader& r, const SiteLimits& limits, Read& out) {
  if (auto v = r.integer("p_norm_us", Need::required)) {
    out.m.p_norm_us = *v;
    out.p_norm_ok = check_pw(r, "p_norm_us", *v, limits);
  }
  if (auto v = r.integer("p_max_us", Need::required)) {
    out.m.p_max_us = *v;
    out.p_max_ok = check_pw(r, "p_max_us", *v, limits);
  }
  if (out.p_norm_ok && out.p_max_ok && out.m.p_norm_us > out.m.p_max_us) {
    r.problem("p_norm_us", render(out.m.p_norm_us),
              "must be <= p_max_us = " + render(out.m.p_max_us) + " (seed 001 eq 8)");
  }
  if (auto v = r.integer("lean_p_norm_us", Need::optional)) {
    if (check_pw(r, "lean_p_norm_us", *v, limits)) {
      if (out.p_max_ok && *v > out.m.p_max_us) {
        r.problem("lean_p_norm_us", render(*v),
                  "must be in [0, p_max_us = " + render(out.m.p_max_us) + "]");
      } else {
        out.m.lean_p_norm_us = *v;
      }
    }
  }
  // The joint mode's floor (issue 14): never above the CoP mode's, so selecting the joint
  // controller can only widen the band downwards, never take a muscle the CoP mode may lower.
  if (auto v = r.integer("joint_min_us", Need::optional)) {
    if (out.p_norm_ok && (*v < 0 || *v > out.m.p_norm_us)) {
      r.problem("joint_min_us", render(*v),
                "must be in [0, p_norm_us = " + render(out.m.p_norm_us) + "]");
    } else if (out.p_norm_ok) {
      out.m.joint_min_us = static_cast<int>(*v);
    }
  }
}

void read_electrode_and_charge(TableReader& r, const SiteLimits& limits, Read& out) {
  if (auto e = r.string("electrode", Need::required)) {
    if (auto parsed = parse_electrode(*e)) {
      out.m.electrode = *parsed;
      out.electrode_ok = true;
    } else {
      r.problem("electrode", "\"" + *e + "\"",
                "must be \"intramuscular\", \"epimysial\", \"nerve_cuff\" or \"surface\"");
    }
  }
  if (auto a = r.number("amplitude_ma", Need::required)) {
    out.m.amplitude_ma = *a;
    out.amplitude_ok = *a >= 0.0;
    if (!out.amplitude_ok) r.problem("amplitude_ma", render(*a), "an amplitude cannot be negative");
  }
  if (auto area = r.number("electrode_area_mm2", Need::optional)) {
    if (*area > 0.0 && *area <= 20000.0) out.m.electrode_area_mm2 = *area;
    else r.problem("electrode_area_mm2", render(*area), "must be > 0 and <= 20000 mm^2");
  }
  if (!out.electrode_ok || !out.amplitude_ok) return;
  const ElectrodeLimits& lim = limits.of(out.m.electrode);
  const std::string type = to_string(out.m.electrode);
  if (out.m.amplitude_ma > lim.amplitude_max_ma) {
    r.problem("amplitude_ma", render(out.m.amplitude_ma),
              "above the " + type + " amplitude limit " + render(lim.amplitude_max_ma) +
                  " mA (electrode." + type + ".amplitude_max_ma, " + limits.source_file + ")");
  }
  if (!out.p_max_ok) return;
  const double q = charge_per_phase_uc(out.m.amplitude_ma, out.m.p_max_us);
  const std::string product = render(out.m.amplitude_ma) + " mA x " + render(out.m.p_max_us) +
                              " us = " + render(q) + " uC per phase";
  // Relative slack for the x1e-3 rounding only: 100 mA x 250 us must equal 25 uC, not exceed it.
  if (q > lim.charge_max_uc * (1.0 + 1e-12)) {
    r.problem("p_max_us", render(out.m.p_max_us),
              "charge " + product + " exceeds the " + type + " limit " +
                  render(lim.charge_max_uc) + " uC (electrode." + type + ".charge_max_uc, " +
                  limits.source_file + ")");
  }
  if (out.m.electrode_area_mm2 && !within_shannon_limit(q, *out.m.electrode_area_mm2)) {
    const double density = q / (*out.m.electrode_area_mm2 / 100.0);
    r.problem("electrode_area_mm2", render(*out.m.electrode_area_mm2),
              "charge " + product + " at " + render(density) +
                  " uC/cm^2 breaks the Shannon limit log10(D) + log10(Q) <= " +
                  render(kShannonK));
  }
}

void read_recruitment(TableReader& r, Read& out) {
  const RecruitmentDefault d = default_recruitment(out.m.electrode);
  const auto threshold = r.integer("threshold_us", Need::optional);
  const auto saturation = r.integer("saturation_us", Need::optional);
  bool ok = true;
  for (auto [key, v] : {std::pair{"threshold_us", threshold}, std::pair{"saturation_us", saturation}}) {
    if (v && (*v < 0 || *v > 1000)) {
      r.problem(key, render(*v), "must be in [0, 1000] us");
      ok = false;
    }
  }
  if (!ok || (r.has("threshold_us") && !threshold) || (r.has("saturation_us") && !saturation)) return;
  out.m.threshold_us = threshold.value_or(d.threshold_us);
  out.m.saturation_us = saturation.value_or(d.saturation_us);
  if (out.m.threshold_us >= out.m.saturation_us) {
    const std::string from = out.electrode_ok ? " (default for " + to_string(out.m.electrode) + ")" : "";
    r.problem("threshold_us", render(out.m.threshold_us) + (threshold ? "" : from),
              "must be < saturation_us = " + render(out.m.saturation_us) + (saturation ? "" : from));
  }
}

void check_set(const std::vector<Read>& all, Problems& problems) {
  std::map<std::string, std::size_t> names;
  std::map<int, std::size_t> channels;
  for (std::size_t i = 0; i < all.size(); ++i) {
    const Muscle& m = all[i].m;
    if (!m.name.empty()) {
      auto [it, fresh] = names.emplace(m.name, i);
      if (!fresh) {
        problems.add("muscle[" + std::to_string(i) + "].name", "\"" + m.name + "\"",
                     "duplicate muscle name (also muscle[" + std::to_string(it->second) + "])");
      }
    }
    if (m.channel > 0) {
      auto [it, fresh] = channels.emplace(m.channel, i);
      if (!fresh) {
        problems.add(muscle_path(m, i) + ".channel", render(m.channel),
                     "duplicate channel (also used by " + muscle_path(all[it->second].m, it->second) + ")");
      }
    }
  }
  // "l_gx" beside "l_gx_1" leaves it unclear which electrode a recording means.
  std::smatch match;
  for (std::size_t i = 0; i < all.size(); ++i) {
    const std::string& n = all[i].m.name;
    if (!std::regex_match(n, match, name_pattern()) || !match[3].matched) continue;
    const std::string base = match[1].str() + "_" + match[2].str();
    if (names.count(base) != 0) {
      problems.add("muscle[" + std::to_string(i) + "].name", "\"" + n + "\"",
                   "ambiguous beside \"" + base + "\": number every electrode of one muscle (" +
                       base + "_1, " + base + "_2)");
    }
  }
}

// strength_scale: a model parameter of the simulated subject (config/model_bounds.toml).
void read_strength_scale(TableReader& r, const ModelBounds& bounds, Read& out) {
  const auto v = r.number("strength_scale", Need::optional);
  if (!v) return;
  const ModelBound& b = bounds.strength_bound(out.m.name);
  if (b.contains(*v)) out.m.strength_scale = *v;
  else r.problem("strength_scale", render(*v), bounds.rule(b, "x seed 000 Table I"));
}

}  // namespace

bool is_muscle_abbreviation(std::string_view abbrev) {
  static const std::regex re("^(" + kAbbreviations + ")$");
  return std::regex_match(abbrev.begin(), abbrev.end(), re);
}

void read_muscles(const toml::array& muscles, const SiteLimits& limits, const ModelBounds& bounds,
                  Problems& problems, std::vector<Muscle>& out) {
  std::vector<Read> all;
  for (std::size_t i = 0; i < muscles.size(); ++i) {
    const std::string index_path = "muscle[" + std::to_string(i) + "]";
    const toml::table* t = muscles.get(i)->as_table();
    if (t == nullptr) {
      problems.add(index_path, render(*muscles.get(i)), "must be a [[muscle]] table");
      continue;
    }
    // Name the muscle in every problem, unknown keys included, once its name is usable.
    const auto* name_node = t->get_as<std::string>("name");
    const bool named = name_node != nullptr && std::regex_match(name_node->get(), name_pattern());
    TableReader r(*t, named ? "muscle[" + name_node->get() + "]" : index_path, problems,
                  {"name", "channel", "function", "plane", "direction", "p_norm_us", "p_max_us",
                   "lean_p_norm_us", "amplitude_ma", "electrode", "electrode_area_mm2",
                   "threshold_us", "saturation_us", "strength_scale", "joint_min_us"});
    Read read;
    if (auto name = r.string("name", Need::required)) {
      if (named) {
        read.m.name = *name;
      } else {
        r.problem("name", "\"" + *name + "\"",
                  "must be <r|l>_<abbrev>[_<n>] with abbrev one of seed 001 Table 2's gs, ta, "
                  "va, vl, am, gx, sm, le, te, rf, gm, ab, ip, tf, sa, ql (e.g. r_gs, l_gx_2)");
      }
    }
    if (auto ch = r.integer("channel", Need::required)) {
      if (*ch >= 1 && *ch <= kMaxChannel) read.m.channel = *ch;
      else r.problem("channel", render(*ch), "must be in [1, " + render(kMaxChannel) + "]");
    }
    read_function_and_plane(r, read);
    read_pulse_widths(r, limits, read);
    read_electrode_and_charge(r, limits, read);
    read_recruitment(r, read);
    read_strength_scale(r, bounds, read);
    all.push_back(std::move(read));
  }
  check_set(all, problems);
  for (Read& read : all) out.push_back(std::move(read.m));
}

}  // namespace stance::config::detail
