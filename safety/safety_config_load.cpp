#include "safety/safety_config_load.hpp"

#include <charconv>
#include <fstream>
#include <cmath>
#include <sstream>
#include <system_error>

#include <toml++/toml.h>

namespace stance::safety {

namespace {

using config::ConfigProblem;

std::string render_number(double v) {
  char buf[64];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  return ec == std::errc{} ? std::string(buf, end) : std::string("?");
}

std::string render(const toml::node& n) {
  if (const auto* s = n.as_string()) return "\"" + s->get() + "\"";
  if (const auto* i = n.as_integer()) return std::to_string(i->get());
  if (const auto* f = n.as_floating_point()) return render_number(f->get());
  if (const auto* b = n.as_boolean()) return b->get() ? "true" : "false";
  if (n.is_table()) return "(table)";
  if (n.is_array()) return "(array)";
  std::ostringstream os;
  n.visit([&os](const auto& v) { os << v; });
  return os.str();
}

class Loader {
 public:
  explicit Loader(std::string file) : file_(std::move(file)) { config_.source_file = file_; }

  void walk(const toml::table& table, const std::string& prefix) {
    for (const auto& [k, node] : table) {
      const std::string key = prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
      if (key == "actions") {
        if (const auto* t = node.as_table()) actions(*t);
        else problem(key, render(node), "must be a table of <flag> = \"<action>\"");
        continue;
      }
      if (const auto* t = node.as_table()) {
        if (!known_prefix(key)) problem(key, "(table)", "unknown table" + suggestion_tables());
        else walk(*t, key);
        continue;
      }
      leaf(key, node);
    }
  }

  void cross_rules() {
    if (config_.seated_plate_min_bw >= config_.seated_plate_max_bw) {
      problem("pre_stand.plate_min_bw", render_number(config_.seated_plate_min_bw),
              "must be below pre_stand.plate_max_bw = " + render_number(config_.seated_plate_max_bw));
    }
  }

  SafetyConfig finish() {
    if (!problems_.empty()) throw config::ConfigError(std::move(problems_));
    return config_;
  }

  void problem(std::string key, std::string value, std::string rule) {
    problems_.push_back(ConfigProblem{file_, std::move(key), std::move(value), std::move(rule)});
  }

 private:
  static bool known_prefix(const std::string& key) {
    for (const SafetyConfigField& f : safety_config_fields()) {
      if (f.key.size() > key.size() && f.key.compare(0, key.size(), key) == 0 &&
          f.key[key.size()] == '.') {
        return true;
      }
    }
    return false;
  }
  static std::string suggestion_tables() {
    return " (known: actions, sensors.force_plates, sensors.walker, sensors.joint_sensors, "
           "sensors.actuator, sensors.stimulator, range, plausibility, readback, loop, "
           "standing, pre_stand)";
  }

  void leaf(const std::string& key, const toml::node& node) {
    const SafetyConfigField* field = nullptr;
    for (const SafetyConfigField& f : safety_config_fields()) {
      if (f.key == key) field = &f;
    }
    if (!field) {
      problem(key, render(node), "unknown key");
      return;
    }
    double v = 0.0;
    if (const auto* i = node.as_integer()) {
      v = static_cast<double>(i->get());
    } else if (const auto* f = node.as_floating_point()) {
      if (field->kind == SafetyConfigField::Kind::integer) {
        problem(key, render(node), "must be an integer (a count, not a measurement)");
        return;
      }
      v = f->get();
    } else {
      problem(key, render(node), "must be a number");
      return;
    }
    if (!field->accepts(v)) {
      problem(key, render(node), field->rule());
      return;
    }
    field->set(config_, v);
  }

  void actions(const toml::table& t) {
    for (const auto& [k, node] : t) {
      const std::string name(k.str());
      const std::string key = "actions." + name;
      const auto id = parse_flag_id(name);
      if (!id) {
        problem(key, render(node), "unknown flag (see safety/flags.hpp for the names)");
        continue;
      }
      const auto* s = node.as_string();
      const auto action = s ? parse_fault_action(s->get()) : std::nullopt;
      if (!action || *action == FaultAction::none) {
        problem(key, render(node),
                "must be one of \"warn\", \"hold_baseline\", \"controlled_sit\", \"stim_off\"");
        continue;
      }
      if (action_is_fixed(*id) && *action != FaultAction::stim_off) {
        problem(key, render(node),
                "is fixed at \"stim_off\" (design.md: e-stop, stimulator output faults and a "
                "broken invariant switch stimulation off)");
        continue;
      }
      if (*action < minimum_action(*id)) {
        problem(key, render(node),
                "must be at least \"" + std::string(to_string(minimum_action(*id))) + "\"");
        continue;
      }
      config_.action[static_cast<std::size_t>(*id)] = *action;
    }
  }

  std::string file_;
  SafetyConfig config_ = default_safety_config();
  std::vector<ConfigProblem> problems_;
};

SafetyConfig load_table(const toml::table& table, Loader& loader) {
  loader.walk(table, "");
  loader.cross_rules();
  return loader.finish();
}

}  // namespace

SafetyConfig parse_safety_config(std::string_view text, const std::string& file_name) {
  Loader loader(file_name);
  toml::table table;
  try {
    table = toml::parse(text, file_name);
  } catch (const toml::parse_error& e) {
    std::ostringstream where;
    where << "not valid TOML: " << e.description() << " (line " << e.source().begin.line
          << ", column " << e.source().begin.column << ")";
    loader.problem("", "", where.str());
    return loader.finish();
  }
  return load_table(table, loader);
}

SafetyConfig load_safety_config(const std::filesystem::path& file) {
  std::error_code ec;
  std::ifstream in;
  if (std::filesystem::is_regular_file(file, ec)) in.open(file, std::ios::binary);
  if (!in.is_open() || !in) {
    Loader loader(file.string());
    loader.problem("", file.string(), "file does not exist, is not a regular file or cannot be read");
    return loader.finish();
  }
  std::ostringstream text;
  text << in.rdbuf();
  return parse_safety_config(text.str(), file.string());
}

std::filesystem::path default_safety_config_path() {
  return config::default_config_dir() / "safety.toml";
}

}  // namespace stance::safety
