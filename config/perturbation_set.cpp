// Perturbation sets (config/perturbation_set.hpp): a grid is easy to write wrong (a percentage
// written as a fraction, a duration in ms), so every key is fixed, every value is checked
// against a stated rule, and the expansion is refused if two perturbations would share an id.
#include "config/perturbation_set.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <optional>
#include <regex>
#include <set>

#include "config/load.hpp"
#include "config/toml_reader.hpp"

namespace stance::config {
namespace {

using detail::kMissing;
using detail::Need;
using detail::Problems;
using detail::render;
using detail::TableReader;

// Three times seed 000's largest pulse (15 % BW, §II.G); beyond half the body weight a push
// is a fall, not a disturbance to recover from, and a value above it is most likely a
// percentage written where a fraction belongs (15 for 0.15).
constexpr double kMagnitudeMaxFractionBw = 0.5;
// Twenty times seed 000's longest pulse (500 ms); a duration above it is most likely in ms.
constexpr double kDurationMaxS = 10.0;
constexpr double kRecoveryMaxS = 60.0;
// A hand-held load at one shoulder: seed 000 §II.I's largest is 20 N amplitude on a 50 N
// offset (a 2.27 kg load, its ref [21]); 200 N is more than one arm's voluntary movement gives
// (judgement) and catches a body weight typed in place of a load.
constexpr double kSinusoidForceMaxN = 200.0;
// Voluntary arm movements are below ~5 Hz; 10 Hz leaves room and catches rad/s for Hz.
constexpr double kFrequencyMaxHz = 10.0;

struct DirectionName {
  const char* name;
  Vec3 unit;
  bool horizontal;
};
// design.md's frame: x anterior, y left, z up.
constexpr DirectionName kDirections[] = {
    {"forward", {1.0, 0.0, 0.0}, true}, {"backward", {-1.0, 0.0, 0.0}, true},
    {"left", {0.0, 1.0, 0.0}, true},    {"right", {0.0, -1.0, 0.0}, true},
    {"up", {0.0, 0.0, 1.0}, false},     {"down", {0.0, 0.0, -1.0}, false}};

struct SiteName {
  const char* name;
  PerturbationSite site;
  bool sided;
};
constexpr SiteName kPulseSites[] = {{"thorax", PerturbationSite::thorax, false},
                                    {"pelvis", PerturbationSite::pelvis, false},
                                    {"femur", PerturbationSite::femur, true},
                                    {"shank", PerturbationSite::shank, true},
                                    {"com", PerturbationSite::com, false}};
constexpr SiteName kSinusoidSites[] = {{"shoulder", PerturbationSite::shoulder, true}};

const std::regex& block_name_pattern() {
  static const std::regex re("^[a-z][a-z0-9-]*$");
  return re;
}

template <class Table>
std::string names_of(const Table& table) {
  std::string out;
  for (const auto& e : table) out += (out.empty() ? "" : ", ") + std::string(e.name);
  return out;
}

template <class Table>
const auto* find_name(const Table& table, const std::string& name) {
  const auto it = std::find_if(std::begin(table), std::end(table),
                               [&](const auto& e) { return name == e.name; });
  return it == std::end(table) ? nullptr : &*it;
}

// A non-empty array of distinct strings, each accepted by `known` (else `rule`).
template <class Known>
std::vector<std::string> read_name_list(TableReader& r, const char* key, Known known,
                                        const std::string& rule) {
  std::vector<std::string> out;
  const toml::array* a = r.array(key, Need::required);
  if (a == nullptr) return out;
  if (a->empty()) r.problem(key, "[]", "must list at least one value");
  for (std::size_t i = 0; i < a->size(); ++i) {
    const std::string path = r.key_path(key) + "[" + std::to_string(i) + "]";
    const auto* s = a->get(i)->as_string();
    if (s == nullptr) {
      r.problems().add(path, render(*a->get(i)), "must be a string");
    } else if (!known(s->get())) {
      r.problems().add(path, "\"" + s->get() + "\"", rule);
    } else if (std::find(out.begin(), out.end(), s->get()) != out.end()) {
      r.problems().add(path, "\"" + s->get() + "\"", "listed twice");
    } else {
      out.push_back(s->get());
    }
  }
  return out;
}

// A non-empty array of distinct finite numbers in (0, hi].
std::vector<double> read_positive_list(TableReader& r, const char* key, double hi,
                                       const std::string& unit_rule) {
  std::vector<double> out;
  const toml::array* a = r.array(key, Need::required);
  if (a == nullptr) return out;
  if (a->empty()) r.problem(key, "[]", "must list at least one value");
  for (std::size_t i = 0; i < a->size(); ++i) {
    const std::string path = r.key_path(key) + "[" + std::to_string(i) + "]";
    const toml::node& n = *a->get(i);
    std::optional<double> v;
    if (const auto* f = n.as_floating_point()) v = f->get();
    if (const auto* k = n.as_integer()) v = static_cast<double>(k->get());
    if (!v || !std::isfinite(*v)) {
      r.problems().add(path, render(n), "must be a finite number");
    } else if (!(*v > 0.0 && *v <= hi)) {
      r.problems().add(path, render(n), "must be > 0 and <= " + render(hi) + " " + unit_rule);
    } else if (std::find(out.begin(), out.end(), *v) != out.end()) {
      r.problems().add(path, render(n), "listed twice");
    } else {
      out.push_back(*v);
    }
  }
  return out;
}

// The block's name, used in every key path of the block once it is usable.
std::string block_path(const toml::table& t, const char* array_key, std::size_t index) {
  const auto* name = t.get_as<std::string>("name");
  if (name != nullptr && std::regex_match(name->get(), block_name_pattern())) {
    return std::string(array_key) + "[" + name->get() + "]";
  }
  return std::string(array_key) + "[" + std::to_string(index) + "]";
}

std::string read_block_name(TableReader& r) {
  auto name = r.string("name", Need::required);
  if (!name) return {};
  if (!std::regex_match(*name, block_name_pattern())) {
    r.problem("name", "\"" + *name + "\"",
              "must be lower-case letters, digits and '-' (it starts every id)");
    return {};
  }
  return *name;
}

std::string site_label(const std::string& site, BodySide side) {
  return side == BodySide::none ? site : site + "-" + to_string(side);
}

BodySide parse_side(const std::string& s) { return s == "left" ? BodySide::left : BodySide::right; }

void read_pulse_block(const toml::table& t, const std::string& path, Problems& problems,
                      std::vector<std::pair<std::string, Perturbation>>& out) {
  TableReader r(
      t, path, problems,
      {"name", "sites", "limb_sides", "directions", "magnitudes_fraction_bw", "durations_s"});
  const std::string name = read_block_name(r);
  const auto sites = read_name_list(
      r, "sites", [](const std::string& s) { return find_name(kPulseSites, s) != nullptr; },
      "unknown pulse site (one of " + names_of(kPulseSites) +
          "; seed 000 §II.G: segment COMs and the system COM)");
  const bool any_sided = std::any_of(sites.begin(), sites.end(), [](const std::string& s) {
    return find_name(kPulseSites, s)->sided;
  });
  std::vector<std::string> sides;
  if (any_sided) {
    sides = read_name_list(
        r, "limb_sides", [](const std::string& s) { return s == "left" || s == "right"; },
        "must be \"left\" or \"right\" (a limb pulse acts on one limb: seed 000 Table V)");
  } else if (r.has("limb_sides")) {
    r.problem("limb_sides", render(*r.node("limb_sides")),
              "only femur and shank have sides; no site here does");
  }
  const auto directions = read_name_list(
      r, "directions",
      [](const std::string& s) {
        const auto* d = find_name(kDirections, s);
        return d != nullptr && d->horizontal;
      },
      "must be forward, backward, left or right (seed 000 §II.G pulses are horizontal)");
  const auto magnitudes = read_positive_list(r, "magnitudes_fraction_bw", kMagnitudeMaxFractionBw,
                                             "x body weight (a fraction: 15 % BW is 0.15)");
  const auto durations = read_positive_list(r, "durations_s", kDurationMaxS, "s (not ms)");
  if (name.empty()) return;
  for (const std::string& site : sites) {
    const SiteName& s = *find_name(kPulseSites, site);
    const std::vector<std::string> site_sides = s.sided ? sides : std::vector<std::string>{"none"};
    for (const std::string& side_name : site_sides) {
      const BodySide side = s.sided ? parse_side(side_name) : BodySide::none;
      for (const std::string& dir : directions) {
        for (double m : magnitudes) {
          for (double d : durations) {
            Perturbation p;
            p.kind = PerturbationKind::pulse;
            p.site = s.site;
            p.side = side;
            p.direction_name = dir;
            p.direction = find_name(kDirections, dir)->unit;
            p.magnitude_fraction_bw = m;
            p.duration_s = d;
            p.id = fmt::format("{}/{}/{}/{:g}pct/{:g}ms", name, site_label(site, side), dir,
                               m * 100.0, d * 1000.0);
            out.emplace_back(path, std::move(p));
          }
        }
      }
    }
  }
}

std::optional<SinusoidComponent> read_component(const toml::table& t, const std::string& path,
                                                Problems& problems) {
  TableReader r(t, path, problems, {"direction", "amplitude_n", "offset_n", "frequency_hz"});
  SinusoidComponent c;
  bool ok = true;
  if (auto d = r.string("direction", Need::required)) {
    if (const auto* named = find_name(kDirections, *d)) {
      c.direction_name = *d;
      c.direction = named->unit;
    } else {
      r.problem("direction", "\"" + *d + "\"",
                "unknown direction (one of " + names_of(kDirections) + ")");
      ok = false;
    }
  } else {
    ok = false;
  }
  const auto amplitude = r.number("amplitude_n", Need::required);
  const auto offset = r.number("offset_n", Need::required);
  const auto frequency = r.number("frequency_hz", Need::required);
  if (amplitude && !(*amplitude >= 0.0 && *amplitude <= kSinusoidForceMaxN)) {
    r.problem("amplitude_n", render(*amplitude),
              "must be >= 0 and <= " + render(kSinusoidForceMaxN) + " N (a hand-held load)");
    ok = false;
  }
  if (offset && amplitude && std::abs(*offset) + *amplitude > kSinusoidForceMaxN) {
    r.problem("offset_n", render(*offset),
              "|offset_n| + amplitude_n must be <= " + render(kSinusoidForceMaxN) +
                  " N (a hand-held load)");
    ok = false;
  }
  if (frequency && !(*frequency > 0.0 && *frequency <= kFrequencyMaxHz)) {
    r.problem("frequency_hz", render(*frequency),
              "must be > 0 and <= " + render(kFrequencyMaxHz) + " Hz (Hz, not rad/s)");
    ok = false;
  }
  if (!ok || !amplitude || !offset || !frequency) return std::nullopt;
  c.amplitude_n = *amplitude;
  c.offset_n = *offset;
  c.frequency_hz = *frequency;
  return c;
}

void read_sinusoid(const toml::table& t, const std::string& path, Problems& problems,
                   std::vector<std::pair<std::string, Perturbation>>& out) {
  TableReader r(t, path, problems, {"name", "site", "side", "support", "duration_s", "components"});
  Perturbation p;
  p.kind = PerturbationKind::sinusoid;
  const std::string name = read_block_name(r);
  bool ok = !name.empty();
  std::string site_name;
  if (auto s = r.string("site", Need::required)) {
    if (const auto* site = find_name(kSinusoidSites, *s)) {
      p.site = site->site;
      site_name = *s;
    } else {
      r.problem("site", "\"" + *s + "\"",
                "unknown sinusoid site (one of " + names_of(kSinusoidSites) +
                    "; seed 000 §II.I loads a shoulder)");
      ok = false;
    }
  } else {
    ok = false;
  }
  if (auto s = r.string("side", Need::required)) {
    if (*s == "left" || *s == "right")
      p.side = parse_side(*s);
    else {
      r.problem("side", "\"" + *s + "\"", "must be \"left\" or \"right\" (which shoulder)");
      ok = false;
    }
  } else {
    ok = false;
  }
  if (auto s = r.string("support", Need::optional)) {
    static const std::map<std::string, ArmSupport> kSupports{{"as-run", ArmSupport::as_run},
                                                             {"right-arm", ArmSupport::right_arm},
                                                             {"left-arm", ArmSupport::left_arm},
                                                             {"two-arm", ArmSupport::two_arm}};
    const auto it = kSupports.find(*s);
    if (it == kSupports.end()) {
      r.problem("support", "\"" + *s + "\"",
                "must be \"as-run\", \"right-arm\", \"left-arm\" or \"two-arm\"");
      ok = false;
    } else if (p.site == PerturbationSite::shoulder &&
               ((it->second == ArmSupport::right_arm && p.side == BodySide::right) ||
                (it->second == ArmSupport::left_arm && p.side == BodySide::left))) {
      r.problem(
          "support", "\"" + *s + "\"",
          "the supporting arm cannot be the loaded one (seed 000 §II.I loads the other shoulder)");
      ok = false;
    } else {
      p.support = it->second;
    }
  }
  if (auto d = r.number("duration_s", Need::required)) {
    if (*d > 0.0 && *d <= kRecoveryMaxS)
      p.duration_s = *d;
    else {
      r.problem("duration_s", render(*d), "must be > 0 and <= " + render(kRecoveryMaxS) + " s");
      ok = false;
    }
  } else {
    ok = false;
  }
  if (const toml::array* a = r.array("components", Need::required)) {
    if (a->empty()) {
      r.problem("components", "[]", "a sinusoidal load needs at least one component");
      ok = false;
    }
    for (std::size_t i = 0; i < a->size(); ++i) {
      const std::string cpath = r.key_path("components") + "[" + std::to_string(i) + "]";
      const toml::table* ct = a->get(i)->as_table();
      if (ct == nullptr) {
        problems.add(cpath, render(*a->get(i)), "must be a [[sinusoids.components]] table");
        ok = false;
        continue;
      }
      if (auto c = read_component(*ct, cpath, problems))
        p.components.push_back(*c);
      else
        ok = false;
    }
  } else {
    ok = false;
  }
  if (!ok) return;
  p.id = fmt::format("{}/{}", name, site_label(site_name, p.side));
  out.emplace_back(path, std::move(p));
}

template <class Reader>
void read_blocks(TableReader& root, const char* key, Reader reader,
                 std::vector<std::pair<std::string, Perturbation>>& out,
                 std::set<std::string>& block_names) {
  const toml::array* a = root.array(key, Need::optional);
  if (a == nullptr) return;
  for (std::size_t i = 0; i < a->size(); ++i) {
    const toml::table* t = a->get(i)->as_table();
    if (t == nullptr) {
      root.problems().add(std::string(key) + "[" + std::to_string(i) + "]", render(*a->get(i)),
                          "must be a [[" + std::string(key) + "]] table");
      continue;
    }
    const std::string path = block_path(*t, key, i);
    if (const auto* name = t->get_as<std::string>("name");
        name != nullptr && !block_names.insert(name->get()).second) {
      root.problems().add(path + ".name", "\"" + name->get() + "\"",
                          "duplicate block name (names start every id)");
    }
    reader(*t, path, root.problems(), out);
  }
}

}  // namespace

std::size_t PerturbationSet::count(PerturbationKind kind) const {
  return static_cast<std::size_t>(
      std::count_if(perturbations.begin(), perturbations.end(),
                    [&](const Perturbation& p) { return p.kind == kind; }));
}

const Perturbation* PerturbationSet::find(const std::string& id) const {
  const auto it = std::find_if(perturbations.begin(), perturbations.end(),
                               [&](const Perturbation& p) { return p.id == id; });
  return it == perturbations.end() ? nullptr : &*it;
}

PerturbationSet load_perturbation_set(const std::filesystem::path& file) {
  Problems problems(file.string());
  const toml::table root_table = detail::parse_or_throw(file, problems);
  TableReader root(root_table, "", problems, {"format", "recovery_s", "pulses", "sinusoids"});
  PerturbationSet set;
  set.source_file = file.string();
  if (auto v = root.integer("format", Need::required)) {
    // Refuse before reading further: keys may mean something else in another format.
    if (*v != kPerturbationFormat) {
      root.problem("format", render(*v),
                   "this loader reads format " + render(kPerturbationFormat) + " only");
      problems.throw_if_any();
    }
    set.format = *v;
  } else {
    problems.throw_if_any();
  }
  if (auto v = root.number("recovery_s", Need::required)) {
    if (*v > 0.0 && *v <= kRecoveryMaxS)
      set.recovery_s = *v;
    else
      root.problem("recovery_s", render(*v), "must be > 0 and <= " + render(kRecoveryMaxS) + " s");
  }
  std::vector<std::pair<std::string, Perturbation>> expanded;  // (block path, perturbation)
  std::set<std::string> block_names;
  read_blocks(root, "pulses", read_pulse_block, expanded, block_names);
  read_blocks(root, "sinusoids", read_sinusoid, expanded, block_names);
  if (!root.has("pulses") && !root.has("sinusoids")) {
    problems.add("pulses", kMissing,
                 "a perturbation set needs at least one [[pulses]] or [[sinusoids]] block");
  }
  std::map<std::string, std::string> seen;  // id -> block path
  for (auto& [path, p] : expanded) {
    auto [it, fresh] = seen.emplace(p.id, path);
    if (!fresh) {
      problems.add(path, "\"" + p.id + "\"",
                   "duplicate perturbation id (also expanded from " + it->second +
                       "): two factor values print alike or a block repeats another");
      continue;
    }
    set.perturbations.push_back(std::move(p));
  }
  problems.throw_if_any();
  return set;
}

std::filesystem::path resolve_perturbation_set_path(const std::string& name_or_path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!name_or_path.empty() && fs::is_regular_file(name_or_path, ec)) return fs::path(name_or_path);
  const fs::path dir = default_config_dir() / "perturbations";
  const bool bare_name = !name_or_path.empty() && name_or_path.find('/') == std::string::npos &&
                         name_or_path.find(".toml") == std::string::npos;
  if (bare_name && fs::is_regular_file(dir / (name_or_path + ".toml"), ec))
    return dir / (name_or_path + ".toml");
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    if (entry.path().extension() == ".toml") names.push_back(entry.path().stem().string());
  }
  std::sort(names.begin(), names.end());
  std::string available;
  for (const auto& n : names) available += (available.empty() ? "" : ", ") + n;
  throw ConfigError(
      {{name_or_path, "perturbations", "\"" + name_or_path + "\"",
        std::string(bare_name ? "no perturbation set of that name" : "no such file") +
            "; available in " + dir.string() + ": " + (available.empty() ? "(none)" : available)}});
}

PerturbationSet load_perturbation_set_by_name(const std::string& name_or_path) {
  return load_perturbation_set(resolve_perturbation_set_path(name_or_path));
}

Vec3 perturbation_force_n(const Perturbation& p, double t_s, double body_weight_n) {
  if (!(t_s >= 0.0 && t_s < p.duration_s)) return {};
  if (p.kind == PerturbationKind::pulse) {
    const double f = p.magnitude_fraction_bw * body_weight_n;
    return {f * p.direction.x, f * p.direction.y, f * p.direction.z};
  }
  Vec3 total;
  for (const SinusoidComponent& c : p.components) {
    const double f =
        c.offset_n + c.amplitude_n * std::sin(2.0 * std::numbers::pi * c.frequency_hz * t_s);
    total = total + Vec3{f * c.direction.x, f * c.direction.y, f * c.direction.z};
  }
  return total;
}

std::string to_string(PerturbationKind kind) {
  return kind == PerturbationKind::pulse ? "pulse" : "sinusoid";
}

std::string to_string(PerturbationSite site) {
  switch (site) {
    case PerturbationSite::thorax:
      return "thorax";
    case PerturbationSite::pelvis:
      return "pelvis";
    case PerturbationSite::femur:
      return "femur";
    case PerturbationSite::shank:
      return "shank";
    case PerturbationSite::com:
      return "com";
    case PerturbationSite::shoulder:
      return "shoulder";
  }
  return "?";
}

std::string to_string(BodySide side) {
  switch (side) {
    case BodySide::none:
      return "none";
    case BodySide::left:
      return "left";
    case BodySide::right:
      return "right";
  }
  return "?";
}

std::string to_string(ArmSupport support) {
  switch (support) {
    case ArmSupport::as_run:
      return "as-run";
    case ArmSupport::right_arm:
      return "right-arm";
    case ArmSupport::left_arm:
      return "left-arm";
    case ArmSupport::two_arm:
      return "two-arm";
  }
  return "?";
}

}  // namespace stance::config
