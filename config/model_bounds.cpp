// Reading config/model_bounds.toml (model_bounds.hpp). A malformed bounds file would let
// identify fit, or tune run, a body nobody has; so it is validated as strictly as a profile.
#include "config/model_bounds.hpp"

#include <system_error>

#include "config/load.hpp"
#include "config/muscles.hpp"
#include "config/toml_reader.hpp"

namespace stance::config {

namespace fs = std::filesystem;

const std::array<UpperExtremityKey, 7>& upper_extremity_keys() {
  using M = UpperExtremityModel;
  using B = ModelBounds;
  static const std::array<UpperExtremityKey, 7> keys{{
      {"delay_s", &M::delay_s, &B::delay_s, "s"},
      {"kp_n_per_m", &M::kp_n_per_m, &B::kp_n_per_m, "N/m"},
      {"ki_n_per_m_s", &M::ki_n_per_m_s, &B::ki_n_per_m_s, "N/(m s)"},
      {"kd_n_s_per_m", &M::kd_n_s_per_m, &B::kd_n_s_per_m, "N s/m"},
      {"intrinsic_stiffness_n_per_m", &M::intrinsic_stiffness_n_per_m,
       &B::intrinsic_stiffness_n_per_m, "N/m"},
      {"intrinsic_damping_n_s_per_m", &M::intrinsic_damping_n_s_per_m,
       &B::intrinsic_damping_n_s_per_m, "N s/m"},
      {"force_cap_bw", &M::force_cap_bw, &B::force_cap_bw, "x body weight"},
  }};
  return keys;
}

const ModelBound& ModelBounds::strength_bound(std::string_view muscle_name) const {
  // <side>_<abbrev>[_<n>]
  const auto first = muscle_name.find('_');
  if (first != std::string_view::npos) {
    const auto rest = muscle_name.substr(first + 1);
    const auto abbrev = rest.substr(0, rest.find('_'));
    const auto it = strength_scale_by_muscle.find(std::string(abbrev));
    if (it != strength_scale_by_muscle.end()) return it->second;
  }
  return strength_scale;
}

UpperExtremityModel ModelBounds::stiffest_upper_extremity() const {
  UpperExtremityModel m;
  for (const UpperExtremityKey& k : upper_extremity_keys()) m.*k.value = (this->*k.bound).max;
  m.delay_s = delay_s.min;  // the quickest arms are the stiffest through the delay
  m.force_cap_bw = UpperExtremityModel{}.force_cap_bw;  // strength, not stiffness: see header
  return m;
}

UpperExtremityModel ModelBounds::most_compliant_upper_extremity() const {
  UpperExtremityModel m;
  for (const UpperExtremityKey& k : upper_extremity_keys()) m.*k.value = (this->*k.bound).min;
  m.delay_s = delay_s.max;
  m.force_cap_bw = UpperExtremityModel{}.force_cap_bw;
  return m;
}

std::string ModelBounds::rule(const ModelBound& b, std::string_view unit) const {
  std::string out = "must be in [";
  out.append(detail::render(b.min)).append(", ").append(detail::render(b.max)).append("]");
  if (!unit.empty()) out.append(" ").append(unit);
  return out.append(" (").append(source_file).append(": ").append(b.source).append(")");
}

namespace {

// One {min, max, source} table at `path`; [strength_scale] may also hold by_muscle, and its
// by_muscle tables may leave min out (`default_min`: the global one holds).
std::optional<ModelBound> read_bound(const toml::node* node, const std::string& path,
                                     detail::Problems& problems, std::optional<double> default_min,
                                     bool allow_by_muscle) {
  if (node == nullptr) {
    problems.add(path, detail::kMissing, "required table is missing (min, max, source)");
    return std::nullopt;
  }
  const toml::table* t = node->as_table();
  if (t == nullptr) {
    problems.add(path, detail::render(*node), "must be a table of min, max and source");
    return std::nullopt;
  }
  detail::TableReader r = allow_by_muscle
                              ? detail::TableReader(*t, path, problems, {"min", "max", "source", "by_muscle"})
                              : detail::TableReader(*t, path, problems, {"min", "max", "source"});
  const auto min = r.number("min", default_min ? detail::Need::optional : detail::Need::required);
  const auto max = r.number("max", detail::Need::required);
  const auto source = r.string("source", detail::Need::required);
  if (source && source->empty()) r.problem("source", "\"\"", "say where the bound comes from");
  if (!max || !source || source->empty() || (!min && (r.has("min") || !default_min))) return std::nullopt;
  ModelBound b{min.value_or(default_min.value_or(0.0)), *max, *source};
  if (b.min < 0.0) {
    r.problem("min", detail::render(b.min),
              "must be >= 0 (the simulated subject refuses negative delays, gains and strengths)");
    return std::nullopt;
  }
  if (!(b.min < b.max)) {
    r.problem("max", detail::render(b.max), "must be > min = " + detail::render(b.min));
    return std::nullopt;
  }
  return b;
}

void require_default_inside(detail::Problems& problems, const std::string& key, const ModelBound& b,
                            double default_value) {
  if (b.contains(default_value)) return;
  // Built by append: GCC 12's -Wrestrict misfires on `"[" + std::string(...)` at -O3.
  std::string range = "[";
  range.append(detail::render(b.min)).append(", ").append(detail::render(b.max)).append("]");
  std::string rule = "must contain the default ";
  rule.append(detail::render(default_value))
      .append(" (config/profile.hpp), or a profile without the key would be out of bounds");
  problems.add(key, std::move(range), std::move(rule));
}

}  // namespace

ModelBounds load_model_bounds(const fs::path& file) {
  detail::Problems problems(file.string());
  const toml::table root_table = detail::parse_or_throw(file, problems);
  detail::TableReader root(root_table, "", problems, {"upper_extremity", "strength_scale"});
  ModelBounds bounds;
  bounds.source_file = file.string();
  const UpperExtremityModel defaults;
  if (const toml::table* ue = root.table("upper_extremity", detail::Need::required)) {
    // Unknown keys are reported by the reader's constructor.
    detail::TableReader r(*ue, "upper_extremity", problems,
                          {"delay_s", "kp_n_per_m", "ki_n_per_m_s", "kd_n_s_per_m",
                           "intrinsic_stiffness_n_per_m", "intrinsic_damping_n_s_per_m",
                           "force_cap_bw"});
    for (const UpperExtremityKey& k : upper_extremity_keys()) {
      const std::string path = r.key_path(k.name);
      if (auto b = read_bound(ue->get(k.name), path, problems, std::nullopt, false)) {
        require_default_inside(problems, path, *b, defaults.*k.value);
        bounds.*k.bound = *b;
      }
    }
  }
  const toml::node* strength = root_table.get("strength_scale");
  if (auto b = read_bound(strength, "strength_scale", problems, std::nullopt, true)) {
    require_default_inside(problems, "strength_scale", *b, 1.0);
    bounds.strength_scale = *b;
    const toml::node* by_node = strength->as_table()->get("by_muscle");
    const toml::table* by = by_node != nullptr ? by_node->as_table() : nullptr;
    if (by_node != nullptr && by == nullptr) {
      problems.add("strength_scale.by_muscle", detail::render(*by_node),
                   "must be a table of muscle abbreviations");
    }
    for (auto it = by != nullptr ? by->begin() : toml::table::const_iterator{};
         by != nullptr && it != by->end(); ++it) {
      const std::string abbrev(it->first.str());
      const std::string path = "strength_scale.by_muscle." + abbrev;
      if (!detail::is_muscle_abbreviation(abbrev)) {
        problems.add(path, detail::render(it->second),
                     "not a muscle abbreviation of seed 001 Table 2 (gs, ta, va, vl, am, gx, sm, "
                     "le, te, rf, gm, ab, ip, tf, sa, ql)");
        continue;
      }
      if (auto mb = read_bound(&it->second, path, problems, b->min, false)) {
        require_default_inside(problems, path, *mb, 1.0);
        bounds.strength_scale_by_muscle.emplace(abbrev, *mb);
      }
    }
  }
  problems.throw_if_any();
  return bounds;
}

fs::path resolve_model_bounds_path(const fs::path& profile_path) {
  const fs::path subjects = profile_path.parent_path();
  if (subjects.filename() == "subjects") {
    const fs::path beside = subjects.parent_path() / "model_bounds.toml";
    std::error_code ec;
    if (fs::is_regular_file(beside, ec)) return beside;
  }
  return default_config_dir() / "model_bounds.toml";
}

}  // namespace stance::config
