// Writing the profile stance-design identify or tune produced: the base profile's TOML with the
// fitted or tuned keys replaced, loaded back before it replaces anything (write_profile.hpp).
#include "config/write_profile.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <system_error>

#include "config/load.hpp"
#include "config/temporary_file.hpp"
#include "config/model_bounds.hpp"
#include "config/toml_reader.hpp"

namespace stance::config {

namespace fs = std::filesystem;

namespace {

void set_gains(toml::table& root, const char* plane, const PidGains& g) {
  toml::table* gains = root["gains"][plane].as_table();
  // load_profile accepted the base, so [gains.ap] and [gains.ml] are there.
  if (gains == nullptr) throw std::logic_error(std::string("base profile has no [gains.") + plane + "]");
  gains->insert_or_assign("kp", g.kp);
  gains->insert_or_assign("kd", g.kd);
  gains->insert_or_assign("ki", g.ki);
  gains->insert_or_assign("n", g.n);
}

toml::table upper_extremity_table(const UpperExtremityModel& ue) {
  return toml::table{{"delay_s", ue.delay_s},
                     {"kp_n_per_m", ue.kp_n_per_m},
                     {"ki_n_per_m_s", ue.ki_n_per_m_s},
                     {"kd_n_s_per_m", ue.kd_n_s_per_m},
                     {"intrinsic_stiffness_n_per_m", ue.intrinsic_stiffness_n_per_m},
                     {"intrinsic_damping_n_s_per_m", ue.intrinsic_damping_n_s_per_m},
                     {"force_cap_bw", ue.force_cap_bw}};
}

void set_strength_scales(toml::table& root, const ProfileOverrides& o, const Profile& base,
                         detail::Problems& problems) {
  toml::array* muscles = root["muscle"].as_array();
  std::set<std::string> seen;
  for (const auto& [name, scale] : o.strength_scales) {
    const std::string key = "muscle[" + name + "].strength_scale";
    if (!seen.insert(name).second) {
      problems.add(key, detail::render(scale), "strength_scale for this muscle given twice");
      continue;
    }
    toml::table* entry = nullptr;
    for (std::size_t i = 0; muscles != nullptr && i < muscles->size(); ++i) {
      toml::table* t = muscles->get(i)->as_table();
      const auto* n = t != nullptr ? t->get_as<std::string>("name") : nullptr;
      if (n != nullptr && n->get() == name) entry = t;
    }
    if (entry == nullptr) {
      std::string names;
      for (const Muscle& m : base.muscles) names += (names.empty() ? "" : ", ") + m.name;
      problems.add(key, detail::render(scale),
                   "no [[muscle]] named \"" + name + "\" in " + base.source_file + " (its muscles: " +
                       names + ")");
      continue;
    }
    entry->insert_or_assign("strength_scale", scale);
  }
}

// Each provenance value is TOML value text; it is parsed here (not pasted into the file), so
// a value can neither break the file nor smuggle in other keys.
toml::table provenance_table(const Provenance& provenance, detail::Problems& problems) {
  toml::table out;
  for (const auto& [key, text] : provenance.entries) {
    const std::string path = "provenance." + key;
    if (key.empty()) {
      problems.add("provenance", "\"\"", "a provenance key must not be empty");
      continue;
    }
    if (out.contains(key)) {
      problems.add(path, text, "provenance key given twice");
      continue;
    }
    try {
      toml::table parsed = toml::parse("v = " + text);
      if (parsed.size() != 1 || !parsed.contains("v")) {
        problems.add(path, text, "must be exactly one TOML value");
        continue;
      }
      out.insert(key, *parsed.get("v"));
    } catch (const toml::parse_error& e) {
      problems.add(path, text,
                   "not a TOML value (" + std::string(e.description()) +
                       "); strings need quotes, e.g. \"\\\"2026-12-21T15:00:00Z\\\"\"");
    }
  }
  return out;
}

// A profile document as TOML. Not toml++'s formatter: that writes floats in 17 significant
// digits (kp = 15.0e-3 would come out as 0.014999999999999999) and the sections in key order;
// here floats are shortest round-trip and the sections follow the profile format's order.
bool is_array_of_tables(const toml::node& n) {
  const auto* a = n.as_array();
  return a != nullptr && !a->empty() && a->is_array_of_tables();
}
bool is_section(const toml::node& n) {
  const auto* t = n.as_table();
  return (t != nullptr && !t->is_inline()) || is_array_of_tables(n);
}

void write_section(std::string& out, const toml::table& t, const std::string& path) {
  bool has_values = false;
  for (auto&& [key, value] : t) has_values = has_values || !is_section(value);
  // A table holding only sub-tables ([gains] above [gains.ap]) needs no header of its own.
  if (!path.empty() && (has_values || t.empty())) out.append("\n[").append(path).append("]\n");
  // "name" first, so a [[muscle]] or [[posture]] reads as the entry it is.
  if (const toml::node* name = t.get("name"); name != nullptr && !is_section(*name)) {
    out.append("name = ").append(detail::toml_value_text(*name)).append("\n");
  }
  for (auto&& [key, value] : t) {
    if (is_section(value) || key.str() == "name") continue;
    out.append(detail::toml_key_text(key.str())).append(" = ").append(detail::toml_value_text(value));
    out.append("\n");
  }
  for (auto&& [key, value] : t) {
    const std::string sub = path.empty() ? detail::toml_key_text(key.str())
                                         : path + "." + detail::toml_key_text(key.str());
    if (const auto* table = value.as_table(); table != nullptr && !table->is_inline()) {
      write_section(out, *table, sub);
    } else if (is_array_of_tables(value)) {
      for (const toml::node& element : *value.as_array()) {
        out.append("\n[[").append(sub).append("]]\n");
        toml::table body = *element.as_table();
        // Sub-tables of an element are written after its values, as [sub.key] headers.
        std::string nested;
        write_section(nested, body, sub);
        // write_section wrote a [sub] header for the element's values; [[sub]] replaces it.
        const std::string header = "\n[" + sub + "]\n";
        if (nested.compare(0, header.size(), header) == 0) nested.erase(0, header.size());
        out += nested;
      }
    }
  }
}

std::string document_text(const toml::table& root) {
  // The order of config/README.md's format table; anything else after it.
  static const char* const order[] = {"subject",         "control",      "gains",  "pulls",
                                      "base_of_support", "force_plates", "posture", "muscle",
                                      "upper_extremity", "limits",       "provenance"};
  std::string out;
  // Root values (an inline `subject = { ... }`) must come before the first [header].
  for (auto&& [key, value] : root) {
    if (is_section(value)) continue;
    out.append(detail::toml_key_text(key.str())).append(" = ").append(detail::toml_value_text(value));
    out.append("\n");
  }
  toml::table rest;
  for (auto&& [key, value] : root) {
    if (is_section(value)) rest.insert(key, value);
  }
  for (const char* key : order) {
    const toml::node* value = rest.get(key);
    if (value == nullptr) continue;
    toml::table one;
    one.insert(key, *value);
    write_section(out, one, "");
    rest.erase(key);
  }
  write_section(out, rest, "");
  return out;
}

// The loader's problems name the temporary file; the operator knows the file as `out`.
ConfigError renamed(const ConfigError& e, const fs::path& tmp, const fs::path& out) {
  std::vector<ConfigProblem> problems = e.problems();
  for (ConfigProblem& p : problems) {
    if (p.file == tmp.string()) p.file = out.string() + " (as it would have been written)";
  }
  return ConfigError(std::move(problems));
}

}  // namespace

Profile write_profile(const Profile& base, const ProfileOverrides& overrides,
                      const Provenance& provenance, const fs::path& out) {
  detail::Problems problems(out.string());
  if (base.source_file.empty() || base.limits.source_file.empty()) {
    problems.add("", "", "the base profile was not loaded from a file (no source_file to rewrite)");
    problems.throw_if_any();
  }
  detail::Problems base_problems(base.source_file);
  toml::table root = detail::parse_or_throw(base.source_file, base_problems);

  if (overrides.gains_ap) set_gains(root, "ap", *overrides.gains_ap);
  if (overrides.gains_ml) set_gains(root, "ml", *overrides.gains_ml);
  if (overrides.upper_extremity) {
    root.insert_or_assign("upper_extremity", upper_extremity_table(*overrides.upper_extremity));
  }
  set_strength_scales(root, overrides, base, problems);
  toml::table prov = provenance_table(provenance, problems);
  problems.throw_if_any();
  if (prov.empty()) root.erase("provenance");
  else root.insert_or_assign("provenance", std::move(prov));

  std::ostringstream text;
  // toml++ keeps no comments (and sorts keys), so the base file stays the place that explains
  // each value; say so where a reader of this file looks first.
  text << "# Written by stance-design from " << base.source_file
       << " (its comments explain the values; toml++ does not keep comments).\n"
       << document_text(root);

  // Checked against the limits and model bounds the base was loaded with (its site file, its
  // config tree), not whatever sits beside `out`.
  const SiteLimits limits = load_limits(base.limits.source_file);
  const ModelBounds bounds = load_model_bounds(resolve_model_bounds_path(base.source_file));
  const fs::path tmp = write_temporary_beside(out, text.str());
  try {
    Profile written = load_profile(tmp, limits, bounds);
    fs::rename(tmp, out);
    written.source_file = out.string();
    return written;
  } catch (const ConfigError& e) {
    std::error_code ec;
    fs::remove(tmp, ec);
    throw renamed(e, tmp, out);
  } catch (...) {
    std::error_code ec;
    fs::remove(tmp, ec);
    throw;
  }
}

}  // namespace stance::config
