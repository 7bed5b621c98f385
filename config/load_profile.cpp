// Subject profiles: the keys are fixed by the foundation issue (people write profiles for new
// subjects from the README), so every key outside that set is an error, not ignored.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <optional>
#include <regex>
#include <string>
#include <vector>

#include "config/joint_network_file.hpp"
#include "config/load.hpp"
#include "config/model_bounds.hpp"
#include "config/muscles.hpp"
#include "config/toml_reader.hpp"
#include "core/units.hpp"

namespace stance::config {
namespace detail {
namespace {

// Plausible adult body data; outside it the number was most likely typed in the wrong unit
// (cm for m, N for kg) or mis-copied.
constexpr double kMassMinKg = 25.0, kMassMaxKg = 200.0;
constexpr double kHeightMinM = 1.2, kHeightMaxM = 2.2;
constexpr double kBmiMin = 15.0, kBmiMax = 45.0;
// Control rate: below 10 Hz the CoP loop cannot react within a 100 ms pull rise (seed 001
// §2.6.2); above 1 kHz the plates and stimulators of the seeds cannot follow.
constexpr double kRateMinHz = 10.0, kRateMaxHz = 1000.0;
constexpr double kRampMaxS = 60.0;
constexpr double kBlendMaxS = 10.0;  // [control] blend_s
// Table 3's largest gain is 15e-3 per mm; 0.1 per mm saturates C at 10 mm of error. A gain
// above it almost certainly copies Table 3 without its x1e-3.
constexpr double kGainMaxPerMm = 0.1;
// Seed 001 §4 kept pulls < 6 % BW so the CoP stayed inside the base of support.
constexpr double kPullMaxPctBw = 10.0;
constexpr double kCoordMaxMm = 1000.0;
constexpr double kBosMinAreaMm2 = 5000.0;  // one adult foot is ~25000 mm^2
constexpr double kToleranceMaxMm = 100.0;

void read_subject(TableReader& root, Subject& s) {
  const toml::table* t = root.table("subject", Need::required);
  if (t == nullptr) return;
  TableReader r(*t, "subject", root.problems(),
                {"name", "mass_kg", "height_m", "age_years", "injury_level", "ais"});
  if (auto v = r.string("name", Need::required)) {
    if (v->empty()) r.problem("name", "\"\"", "must not be empty");
    s.name = *v;
  }
  const auto mass = r.number("mass_kg", Need::required);
  const auto height = r.number("height_m", Need::required);
  const bool mass_ok = mass && r.require_range("mass_kg", *mass, kMassMinKg, kMassMaxKg, "kg");
  const bool height_ok =
      height && r.require_range("height_m", *height, kHeightMinM, kHeightMaxM, "m (not cm)");
  if (mass) s.mass_kg = *mass;
  if (height) s.height_m = *height;
  if (mass_ok && height_ok) {
    const double bmi = *mass / (*height * *height);
    if (bmi < kBmiMin || bmi > kBmiMax) {
      r.problem("mass_kg", render(*mass),
                "implausible with height_m = " + render(*height) + ": mass/height^2 = " +
                    render(std::round(bmi * 10.0) / 10.0) + " kg/m^2, outside [" +
                    render(kBmiMin) + ", " + render(kBmiMax) + "]");
    }
  }
  if (auto v = r.integer("age_years", Need::optional)) {
    if (r.require_range("age_years", *v, 0, 120, "years")) s.age_years = *v;
  }
  if (auto v = r.string("injury_level", Need::optional)) {
    if (v->empty()) r.problem("injury_level", "\"\"", "must not be empty when given");
    else s.injury_level = *v;
  }
  if (auto v = r.string("ais", Need::optional)) {
    if (v->size() == 1 && (*v)[0] >= 'A' && (*v)[0] <= 'E') s.ais = *v;
    else r.problem("ais", "\"" + *v + "\"", "must be an AIS grade \"A\" to \"E\"");
  }
}

void read_control(TableReader& root, ControlSettings& c) {
  const toml::table* t = root.table("control", Need::required);
  if (t == nullptr) return;
  TableReader r(*t, "control", root.problems(),
                {"rate_hz", "sit_to_stand_s", "stand_to_sit_s", "posture_change_s", "cop_filter",
                 "mode", "blend_s"});
  if (auto v = r.number("rate_hz", Need::required)) {
    if (r.require_range("rate_hz", *v, kRateMinHz, kRateMaxHz, "Hz")) c.rate_hz = *v;
  }
  for (auto [key, field] : {std::pair{"sit_to_stand_s", &c.sit_to_stand_s},
                            std::pair{"stand_to_sit_s", &c.stand_to_sit_s},
                            std::pair{"posture_change_s", &c.posture_change_s}}) {
    if (auto v = r.number(key, Need::optional)) {
      if (*v > 0.0 && *v <= kRampMaxS) *field = *v;
      else r.problem(key, render(*v), "must be > 0 and <= " + render(kRampMaxS) + " s");
    }
  }
  if (auto v = r.string("cop_filter", Need::optional)) {
    if (*v == "none") {
      c.cop_filter = CopFilter::none;
    } else if (*v == "butterworth3_10hz") {
      c.cop_filter = CopFilter::butterworth3_10hz;
      // A 10 Hz cutoff (seed 002 §III) needs a sampling rate above its Nyquist rate.
      if (c.rate_hz <= 20.0) {
        r.problem("cop_filter", "\"" + *v + "\"",
                  "a 10 Hz Butterworth needs rate_hz > 20 (Nyquist); rate_hz is " + render(c.rate_hz));
      }
    } else {
      r.problem("cop_filter", "\"" + *v + "\"", "must be \"none\" or \"butterworth3_10hz\"");
    }
  }
  if (auto v = r.string("mode", Need::optional)) {
    if (auto m = parse_controller_mode(*v)) c.mode = *m;
    else r.problem("mode", "\"" + *v + "\"", "must be \"cop\" or \"joint\"");
  }
  if (auto v = r.number("blend_s", Need::optional)) {
    // Long enough to spread a controller change over several ticks, short enough that the
    // operator is not left with a mixture of two controllers for long.
    if (*v > 0.0 && *v <= kBlendMaxS) c.blend_s = *v;
    else r.problem("blend_s", render(*v), "must be > 0 and <= " + render(kBlendMaxS) + " s");
  }
}

void read_gains(TableReader& root, PidGains& ap, PidGains& ml) {
  const toml::table* t = root.table("gains", Need::required);
  if (t == nullptr) return;
  TableReader g(*t, "gains", root.problems(), {"ap", "ml"});
  for (auto [plane, gains] : {std::pair{"ap", &ap}, std::pair{"ml", &ml}}) {
    const toml::table* pt = g.table(plane, Need::required);
    if (pt == nullptr) continue;
    TableReader r(*pt, g.key_path(plane), root.problems(), {"kp", "kd", "ki", "n"});
    for (auto [key, field] : {std::pair{"kp", &gains->kp}, std::pair{"kd", &gains->kd},
                              std::pair{"ki", &gains->ki}}) {
      if (auto v = r.number(key, Need::required)) {
        if (*v < 0.0) {
          r.problem(key, render(*v), "a gain cannot be negative (the plane's sign is in each muscle's direction)");
        } else if (*v > kGainMaxPerMm) {
          r.problem(key, render(*v), "must be <= " + render(kGainMaxPerMm) +
                                         " per mm of CoP (seed 001 Table 3 is x1e-3: 15.0 there is 15.0e-3 here)");
        } else {
          *field = *v;
        }
      }
    }
    if (auto v = r.number("n", Need::required)) {
      if (*v >= 2.0 && *v <= 20.0) gains->n = *v;
      else r.problem("n", render(*v), "derivative filter constant must be in [2, 20] (seed 001 §2.4)");
    }
  }
}

void read_pulls(TableReader& root, Pulls& p) {
  const toml::table* t = root.table("pulls", Need::required);
  if (t == nullptr) return;
  TableReader r(*t, "pulls", root.problems(), {"fo_pct_bw", "ba_pct_bw", "ri_pct_bw", "le_pct_bw"});
  for (auto [key, field] : {std::pair{"fo_pct_bw", &p.fo_pct_bw}, std::pair{"ba_pct_bw", &p.ba_pct_bw},
                            std::pair{"ri_pct_bw", &p.ri_pct_bw}, std::pair{"le_pct_bw", &p.le_pct_bw}}) {
    if (auto v = r.number(key, Need::required)) {
      if (r.require_range(key, *v, 0.0, kPullMaxPctBw, "% body weight")) *field = *v;
    }
  }
}

double polygon_area(const std::vector<Vec2>& poly) {
  double twice = 0.0;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    twice += poly[j].x * poly[i].y - poly[i].x * poly[j].y;
  }
  return std::abs(twice) / 2.0;
}

void read_base_of_support(TableReader& root, std::vector<Vec2>& polygon) {
  const toml::table* t = root.table("base_of_support", Need::required);
  if (t == nullptr) return;
  TableReader r(*t, "base_of_support", root.problems(), {"polygon_mm"});
  const toml::array* a = r.array("polygon_mm", Need::required);
  if (a == nullptr) return;
  const std::string key = r.key_path("polygon_mm");
  std::vector<Vec2> read;
  for (std::size_t i = 0; i < a->size(); ++i) {
    const std::string vkey = key + "[" + std::to_string(i) + "]";
    auto v = read_pair(*a->get(i), vkey, root.problems());
    if (!v) return;
    if (std::abs(v->x) > kCoordMaxMm || std::abs(v->y) > kCoordMaxMm) {
      root.problems().add(vkey, render(*a->get(i)),
                          "vertex more than " + render(kCoordMaxMm) + " mm from the origin between the ankles");
      return;
    }
    read.push_back(*v);
  }
  if (read.size() < 3) {
    root.problems().add(key, render(*a), "a base of support polygon needs at least 3 vertices");
    return;
  }
  if (polygon_area(read) < kBosMinAreaMm2) {
    root.problems().add(key, render(*a),
                        "encloses " + render(polygon_area(read)) + " mm^2, less than " +
                            render(kBosMinAreaMm2) + " mm^2 (vertices are in mm, not m)");
    return;
  }
  polygon = std::move(read);
}

void read_force_plates(TableReader& root, ForcePlatePlacement& plates) {
  const toml::table* t = root.table("force_plates", Need::optional);
  if (t == nullptr) return;
  TableReader r(*t, "force_plates", root.problems(), {"left_center_mm", "right_center_mm"});
  ForcePlatePlacement read = plates;
  bool ok = true;
  for (auto [key, field] : {std::pair{"left_center_mm", &read.left_center_m},
                            std::pair{"right_center_mm", &read.right_center_m}}) {
    if (!r.has(key)) continue;
    auto v = r.pair(key, Need::optional);
    if (!v) { ok = false; continue; }
    if (std::abs(v->x) > kCoordMaxMm || std::abs(v->y) > kCoordMaxMm) {
      r.problem(key, render(*r.node(key)), "more than " + render(kCoordMaxMm) + " mm from the origin");
      ok = false;
      continue;
    }
    *field = Vec2{mm_to_m(v->x), mm_to_m(v->y)};
  }
  if (ok && !(read.left_center_m.y > read.right_center_m.y)) {
    const std::string written = r.has("left_center_mm") ? render(*r.node("left_center_mm"))
                                                         : "(default [0, 110])";
    r.problem("left_center_mm", written,
              "the left plate must be at larger y than the right one (y points left)");
    ok = false;
  }
  if (ok) plates = read;
}

void read_postures(TableReader& root, const std::vector<Vec2>& bos, std::vector<Posture>& out) {
  const toml::array* a = root.array("posture", Need::required);
  if (a == nullptr) return;
  static const std::regex name_re("^[a-z][a-z0-9-]*$");
  Problems& problems = root.problems();
  for (std::size_t i = 0; i < a->size(); ++i) {
    const std::string index_path = "posture[" + std::to_string(i) + "]";
    const toml::table* t = a->get(i)->as_table();
    if (t == nullptr) {
      problems.add(index_path, render(*a->get(i)), "must be a [[posture]] table");
      continue;
    }
    const auto* name_node = t->get_as<std::string>("name");
    const bool named = name_node != nullptr && std::regex_match(name_node->get(), name_re);
    TableReader r(*t, named ? "posture[" + name_node->get() + "]" : index_path, problems,
                  {"name", "target_x_mm", "target_y_mm", "tolerance_mm"});
    Posture p;
    if (auto name = r.string("name", Need::required)) {
      if (named) {
        p.name = *name;
      } else {
        r.problem("name", "\"" + *name + "\"",
                  "must be lower-case letters, digits and '-' (e.g. \"forward-right\")");
      }
    }
    for (const auto& seen : out) {
      if (!p.name.empty() && seen.name == p.name) {
        problems.add(index_path + ".name", "\"" + p.name + "\"", "duplicate posture name");
      }
    }
    const auto x = r.number("target_x_mm", Need::required);
    const auto y = r.number("target_y_mm", Need::required);
    if (auto tol = r.number("tolerance_mm", Need::required)) {
      if (*tol > 0.0 && *tol <= kToleranceMaxMm) p.tolerance_mm = *tol;
      else r.problem("tolerance_mm", render(*tol), "must be > 0 and <= " + render(kToleranceMaxMm) + " mm");
    }
    if (x && y) {
      p.target_x_mm = *x;
      p.target_y_mm = *y;
      if (bos.size() >= 3 && !inside_polygon(bos, Vec2{*x, *y})) {
        r.problem("target_x_mm", "(" + render(*x) + ", " + render(*y) + ") mm",
                  "target outside the base of support polygon (base_of_support.polygon_mm)");
      }
    }
    out.push_back(p);
  }
  const bool has_erect = std::any_of(out.begin(), out.end(), [](const Posture& p) { return p.name == "erect"; });
  if (!has_erect) {
    std::string names;
    for (const auto& p : out) names += (names.empty() ? "" : ", ") + p.name;
    problems.add("posture", "[" + names + "]", "needs a [[posture]] named \"erect\" (the standing baseline)");
  }
}

// The simulated subject's arm model (sim/upper_extremity.hpp); every key optional, absent keys
// keep UpperExtremityModel's defaults so a profile without the table simulates as before.
void read_upper_extremity(TableReader& root, const ModelBounds& bounds, UpperExtremityModel& ue) {
  const toml::table* t = root.table("upper_extremity", Need::optional);
  if (t == nullptr) return;
  TableReader r(*t, "upper_extremity", root.problems(),
                {"delay_s", "kp_n_per_m", "ki_n_per_m_s", "kd_n_s_per_m",
                 "intrinsic_stiffness_n_per_m", "intrinsic_damping_n_s_per_m", "force_cap_bw"});
  for (const UpperExtremityKey& k : upper_extremity_keys()) {
    const auto v = r.number(k.name, Need::optional);
    if (!v) continue;
    const ModelBound& b = bounds.*k.bound;
    if (b.contains(*v)) ue.*k.value = *v;
    else r.problem(k.name, render(*v), bounds.rule(b, k.unit));
  }
}

// The simulated joint sensors; every key optional, absent keys keep JointSensorModel's
// defaults.
void read_joint_sensors(TableReader& root, JointSensorModel& js) {
  const toml::table* t = root.table("joint_sensors", Need::optional);
  if (t == nullptr) return;
  TableReader r(*t, "joint_sensors", root.problems(), {"noise_rad", "noise_rad_s", "delay_s"});
  const struct {
    const char* key;
    double JointSensorModel::*value;
    double hi;
    const char* unit;
  } keys[] = {{"noise_rad", &JointSensorModel::noise_rad, 0.1, "rad"},
              {"noise_rad_s", &JointSensorModel::noise_rad_s, 1.0, "rad/s"},
              {"delay_s", &JointSensorModel::delay_s, 0.2, "s"}};
  for (const auto& k : keys) {
    const auto v = r.number(k.key, Need::optional);
    if (v && r.require_range(k.key, *v, 0.0, k.hi, k.unit)) js.*k.value = *v;
  }
}

// Seed 000 (000_cc065218b069bf0a.txt) §II.H bounds every eq 4 gain to [0, 20].
constexpr double kAnnPdGainMax = 20.0;
namespace fs = std::filesystem;

// [joint_feedback]: which joint controller `joint` mode runs, and for ann_pd eq 4's gains and
// the network file (loaded here, so a bad network stops the profile like any bad key). The
// network file's own problems name that file; they are returned in `network_problems`.
void read_joint_feedback(TableReader& root, const fs::path& profile_file,
                         const std::vector<Muscle>& muscles, std::optional<JointFeedback>& out,
                         std::vector<ConfigProblem>& network_problems) {
  const toml::table* t = root.table("joint_feedback", Need::optional);
  if (t == nullptr) return;
  TableReader r(*t, "joint_feedback", root.problems(), {"law", "network", "kp", "kd"});
  JointFeedback jf;
  const auto law = r.string("law", Need::required);
  if (!law) return;
  if (*law == "ann_pd") {
    jf.law = JointLaw::ann_pd;
  } else if (*law == "pd_gravity") {
    jf.law = JointLaw::pd_gravity;
  } else {
    r.problem("law", "\"" + *law + "\"", "must be \"ann_pd\" or \"pd_gravity\"");
    return;
  }
  if (jf.law == JointLaw::pd_gravity) {
    // Seed 002's PD + gravity compensation has its own gains (N m/rad, §IV.A); eq 4's unitless
    // 0-20 gains and a network mean nothing to it, so writing them is a mistake to report.
    for (const char* key : {"network", "kp", "kd"}) {
      if (r.has(key)) {
        r.problem(key, render(*r.node(key)), "used by law = \"ann_pd\" only, not \"pd_gravity\"");
      }
    }
    out = std::move(jf);
    return;
  }
  for (auto [key, gains] : {std::pair{"kp", &jf.kp}, std::pair{"kd", &jf.kd}}) {
    const toml::array* a = r.array(key, Need::required);
    if (a == nullptr) continue;
    if (a->size() != kJointCount) {
      r.problem(key, render(*a),
                "must hold 9 gains, one per feedback DOF in seed 000's order (trunk pitch, r/l "
                "ankle PF, r/l knee FE, r/l hip FE, r/l hip AbAd), not " +
                    std::to_string(a->size()));
      continue;
    }
    for (std::size_t k = 0; k < kJointCount; ++k) {
      const toml::node& e = *a->get(k);
      const std::string at = std::string(key) + "[" + std::to_string(k) + "]";
      std::optional<double> v;
      if (const auto* i = e.as_integer()) v = static_cast<double>(i->get());
      if (const auto* f = e.as_floating_point()) v = f->get();
      if (!v || !std::isfinite(*v) || *v < 0.0 || *v > kAnnPdGainMax) {
        r.problem(at, render(e), "must be a number in [0, 20] (seed 000 §II.H's gain bounds)");
        continue;
      }
      (*gains)[k] = *v;
    }
  }
  if (auto net = r.string("network", Need::required)) {
    jf.network = *net;
    const fs::path path = profile_file.parent_path() / *net;
    std::error_code ec;
    if (net->empty() || !fs::is_regular_file(path, ec)) {
      r.problem("network", "\"" + *net + "\"",
                "no network file at " + path.string() +
                    " (the path is relative to the profile's directory)");
    } else {
      try {
        jf.network_data = load_joint_network(path, muscles);
      } catch (const ConfigError& e) {
        network_problems = e.problems();
        r.problem("network", "\"" + *net + "\"",
                  "the network file was refused (its problems follow)");
      }
    }
  }
  out = std::move(jf);
}

// [provenance]: a record of where a written profile came from. Free keys, any TOML values,
// kept as TOML text; nothing runs from it.
void read_provenance(TableReader& root, std::optional<Provenance>& out) {
  const toml::table* t = root.table("provenance", Need::optional);
  if (t == nullptr) return;
  Provenance p;
  for (auto&& [key, value] : *t) p.entries.emplace_back(std::string(key.str()), toml_value_text(value));
  out = std::move(p);
}

// Ramps move every channel from 0 to its baseline (and between erect and lean baselines); the
// interlock's slew limit is a backstop above them, so a ramp that breaks it is a config error.
void check_ramps_against_slew(TableReader& root, const Profile& p) {
  const double slew = p.limits.slew_limit_us_per_s;
  if (!(slew > 0.0)) return;
  struct Ramp { const char* key; double seconds; bool posture; };
  const Ramp ramps[] = {{"sit_to_stand_s", p.control.sit_to_stand_s, false},
                        {"stand_to_sit_s", p.control.stand_to_sit_s, false},
                        {"posture_change_s", p.control.posture_change_s, true}};
  for (const Ramp& ramp : ramps) {
    const Muscle* worst = nullptr;
    int worst_step = 0;
    for (const Muscle& m : p.muscles) {
      const int lean = m.lean_p_norm_us.value_or(m.p_norm_us);
      const int step = ramp.posture ? std::abs(lean - m.p_norm_us) : std::max(m.p_norm_us, lean);
      if (step > worst_step) { worst = &m; worst_step = step; }
    }
    if (worst != nullptr && worst_step / ramp.seconds > slew) {
      root.problems().add("control." + std::string(ramp.key), render(ramp.seconds),
                          "ramping " + worst->name + " by " + render(worst_step) + " us in " +
                              render(ramp.seconds) + " s is " + render(worst_step / ramp.seconds) +
                              " us/s, above slew_limit_us_per_s = " + render(slew) + " (" +
                              p.limits.source_file + ")");
    }
  }
}

}  // namespace
}  // namespace detail

Profile load_profile(const std::filesystem::path& file, const SiteLimits& limits) {
  return load_profile(file, limits, load_model_bounds(resolve_model_bounds_path(file)));
}

Profile load_profile(const std::filesystem::path& file, const SiteLimits& limits,
                     const ModelBounds& bounds) {
  using namespace detail;
  Problems problems(file.string());
  const toml::table root_table = parse_or_throw(file, problems);
  TableReader root(root_table, "", problems,
                   {"subject", "control", "gains", "pulls", "base_of_support", "posture", "muscle",
                    "force_plates", "limits", "upper_extremity", "joint_sensors", "joint_feedback",
                    "provenance"});
  Profile p;
  p.source_file = file.string();
  p.limits = limits;
  if (const toml::table* t = root.table("limits", Need::optional)) {
    read_limits(*t, "limits", problems, /*narrowing=*/true, limits, p.limits);
  }
  read_subject(root, p.subject);
  read_control(root, p.control);
  read_gains(root, p.gains_ap, p.gains_ml);
  read_pulls(root, p.pulls);
  read_base_of_support(root, p.base_of_support_mm);
  read_force_plates(root, p.plates);
  read_postures(root, p.base_of_support_mm, p.postures);
  read_upper_extremity(root, bounds, p.upper_extremity);
  read_joint_sensors(root, p.joint_sensors);
  read_provenance(root, p.provenance);
  if (const toml::array* muscles = root.array("muscle", Need::required)) {
    if (muscles->empty()) problems.add("muscle", "[]", "a profile needs at least one [[muscle]]");
    read_muscles(*muscles, p.limits, bounds, problems, p.muscles);
  }
  std::vector<ConfigProblem> network_problems;
  detail::read_joint_feedback(root, file, p.muscles, p.joint_feedback, network_problems);
  check_ramps_against_slew(root, p);
  if (!network_problems.empty()) {
    // One ConfigError with the profile's problems and then the network file's.
    std::vector<ConfigProblem> all;
    try {
      problems.throw_if_any();
    } catch (const ConfigError& e) {
      all = e.problems();
    }
    all.insert(all.end(), network_problems.begin(), network_problems.end());
    throw ConfigError(std::move(all));
  }
  problems.throw_if_any();
  return p;
}

}  // namespace stance::config
