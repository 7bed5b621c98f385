#include "app/scenario_file.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <fmt/format.h>
#include <toml++/toml.h>

#include "app/scenario_toml.hpp"
#include "sim/fault_injection/fault_injector.hpp"

namespace stance::app {

namespace fs = std::filesystem;
using sim::faults::FaultSpec;
using scenario_toml::Problems;
using scenario_toml::render;
using scenario_toml::Table;

namespace {

// The longest run a scenario may ask for: an hour of standing is already beyond any session.
constexpr double kMaxDurationS = 3600.0;

constexpr std::string_view kInvariants[] = {"pw_within_limits", "subject_upright",
                                            "no_stimulation_in_sit", "no_fault"};

std::string join_names(std::initializer_list<std::string_view> names) {
  std::string out;
  for (auto n : names) out += (out.empty() ? "" : ", ") + std::string(n);
  return out;
}

void read_header(const toml::table& root, Scenario& s, Problems& p) {
  const toml::node* node = root.get("scenario");
  if (!node || !node->is_table()) {
    p.add("scenario", node ? render(*node) : "(missing)",
          "a [scenario] table with subject, seed and duration_s is required");
    return;
  }
  Table t(*node->as_table(), "scenario", p,
          {"subject", "seed", "duration_s", "description", "stimulation", "walker", "limits",
           "model"});
  if (auto v = t.string("subject", true)) {
    if (v->empty()) t.problem("subject", "\"\"", "must name a profile (e.g. \"S1\") or a path");
    s.subject = *v;
  }
  if (const toml::node* seed = t.get("seed", true)) {
    const auto* i = seed->as_integer();
    if (!i || i->get() < 0) {
      t.problem("seed", render(*seed), "must be a whole number >= 0");
    } else {
      s.seed = static_cast<std::uint64_t>(i->get());
    }
  }
  if (auto v = t.number("duration_s", true)) {
    if (*v <= 0.0 || *v > kMaxDurationS) {
      t.problem("duration_s", t.value_text("duration_s"),
                fmt::format("must be in (0, {}] s", kMaxDurationS));
    } else {
      s.duration = from_seconds(*v);
    }
  }
  if (auto v = t.string("description", false)) s.description = *v;
  if (auto v = t.string("stimulation", false)) {
    if (auto m = parse_stimulation_mode(*v)) {
      s.stimulation = *m;
    } else {
      t.problem("stimulation", "\"" + *v + "\"", "must be one of: feedback, baseline, none");
    }
  }
  if (auto v = t.boolean("walker")) s.walker = *v;
  if (auto v = t.string("model", false)) {
    if (auto m = sim::parse_subject_model(*v)) {
      s.model = *m;
    } else {
      t.problem("model", "\"" + *v + "\"",
                "must be one of: two-plane (rung 1, the default), 3d (rung 2: MuJoCo "
                "musculoskeletal model)");
    }
  }
  if (auto v = t.string("limits", false)) s.limits = fs::path(*v);
}

// t_s of an [[at]] or a window bound: inside the run.
bool check_time(Table& t, std::string_view key, double v, const Scenario& s) {
  if (v < 0.0 || (s.duration > 0 && from_seconds(v) > s.duration)) {
    t.problem(key, fmt::format("{}", v),
              fmt::format("must be in [0, duration_s = {}] s", to_seconds(s.duration)));
    return false;
  }
  return true;
}

void read_event(const toml::table& tt, const std::string& path, Scenario& s, Problems& p) {
  const bool is_fault = tt.get("fault") != nullptr;
  Table t(tt, path, p,
          is_fault ? std::initializer_list<std::string_view>{"t_s", "fault", "mode", "magnitude",
                                                             "rate", "duration_s", "direction"}
                   : std::initializer_list<std::string_view>{"t_s", "command"});
  ScenarioEvent e;
  e.key = path;
  if (auto v = t.number("t_s", true); v && check_time(t, "t_s", *v, s)) e.t = from_seconds(*v);
  if (is_fault && t.has("command")) {
    t.problem("command", t.value_text("command"),
              "an [[at]] entry is either a command or a fault, not both");
  }
  if (!is_fault) {
    const auto text = t.string("command", true);
    if (!text) return;
    const states::ParsedCommand parsed = states::parse_command(*text);
    if (!parsed.command) {
      t.problem("command", "\"" + *text + "\"", parsed.error);
      return;
    }
    e.command = parsed.command;
    e.command_text = *text;
    s.events.push_back(std::move(e));
    return;
  }

  FaultSpec f;
  f.onset = e.t;
  bool ok = true;
  if (auto text = t.string("fault", true)) {
    sim::faults::ParsedTarget target = sim::faults::parse_target(*text);
    if (target.target) {
      f.target = *target.target;
    } else {
      t.problem("fault", "\"" + *text + "\"", target.error);
      ok = false;
    }
  } else {
    ok = false;
  }
  if (auto m = t.string("mode", true)) {
    if (auto mode = sim::faults::parse_mode(*m)) {
      f.mode = *mode;
    } else {
      t.problem("mode", "\"" + *m + "\"",
                ok ? "unknown mode; " + std::string(sim::faults::to_string(f.target.device)) +
                         " accepts: " + sim::faults::allowed_modes(f.target.device)
                   : "unknown mode");
      ok = false;
    }
  } else {
    ok = false;
  }
  f.magnitude = t.number("magnitude", false);
  f.rate = t.number("rate", false);
  if (t.has("duration_s")) {
    if (auto d = t.number("duration_s", false)) {
      if (*d > 0.0) {
        f.duration = from_seconds(*d);
      } else {
        t.problem("duration_s", t.value_text("duration_s"), "must be > 0");
        ok = false;
      }
    }
  }
  if (auto d = t.string("direction", false)) {
    if (auto dir = parse_pull_direction(*d)) {
      f.direction = *dir;
    } else {
      t.problem("direction", "\"" + *d + "\"", "must be one of FO, BA, RI, LE");
      ok = false;
    }
  }
  if (!ok) return;
  for (const sim::faults::SpecProblem& sp : sim::faults::check_spec(f)) {
    t.problem(sp.key, t.value_text(sp.key), sp.rule);
    ok = false;
  }
  if (!ok) return;
  if (f.target.device == sim::faults::TargetDevice::subject_engine &&
      s.model != sim::SubjectModel::three_d) {
    t.problem("fault", "\"" + f.target.text + "\"",
              fmt::format("corrupts the 3-D subject's physics engine; this scenario's model is {}, "
                          "which has none: needs [scenario] model = \"3d\"",
                          sim::to_string(s.model)));
    return;
  }
  e.fault = f;
  s.events.push_back(std::move(e));
}

void read_expectation(const toml::table& tt, const std::string& path, Scenario& s, Problems& p) {
  Table t(tt, path, p,
          {"within_s", "state", "action", "flag", "reason", "upright", "subject_fault", "always"});
  Expectation x;
  x.key = path;
  const bool within = t.has("within_s");
  const bool always = t.has("always");
  if (within == always) {
    t.problem(within ? "always" : "within_s", within ? t.value_text("always") : "(missing)",
              "an [[expect]] entry has exactly one of within_s = [t0, t1] or always = \"...\"");
    return;
  }
  if (always) {
    for (auto k : {"state", "action", "flag", "reason", "upright", "subject_fault"}) {
      if (t.has(k)) t.problem(k, t.value_text(k), "only a within_s expectation takes " + std::string(k));
    }
    const auto name = t.string("always", true);
    if (!name) return;
    const auto inv = parse_invariant(*name);
    if (!inv) {
      t.problem("always", "\"" + *name + "\"",
                "must be one of: " + join_names({kInvariants[0], kInvariants[1], kInvariants[2],
                                                 kInvariants[3]}));
      return;
    }
    x.invariant = *inv;
    s.expectations.push_back(std::move(x));
    return;
  }
  x.within = true;
  const toml::node* w = t.get("within_s", true);
  const toml::array* a = w ? w->as_array() : nullptr;
  std::optional<double> bounds[2];
  if (a && a->size() == 2) {
    for (std::size_t k = 0; k < 2; ++k) {
      const toml::node& e = *a->get(k);
      if (e.is_integer()) bounds[k] = static_cast<double>(e.as_integer()->get());
      if (e.is_floating_point() && std::isfinite(e.as_floating_point()->get())) {
        bounds[k] = e.as_floating_point()->get();
      }
    }
  }
  if (!bounds[0] || !bounds[1]) {
    t.problem("within_s", render(*w), "must be [t0, t1], two finite numbers of seconds");
  } else if (*bounds[0] > *bounds[1]) {
    t.problem("within_s", render(*w), "t0 must not be after t1");
  } else if (check_time(t, "within_s", *bounds[0], s) && check_time(t, "within_s", *bounds[1], s)) {
    x.from = from_seconds(*bounds[0]);
    x.to = from_seconds(*bounds[1]);
  }
  if (auto v = t.string("state", false)) {
    x.state = states::parse_state(*v);
    if (!x.state) {
      t.problem("state", "\"" + *v + "\"",
                "must be one of: sit, stand, lean-target, perturbed, recovery, fault");
    }
  }
  if (auto v = t.string("action", false)) {
    x.action = safety::parse_fault_action(*v);
    if (!x.action) {
      t.problem("action", "\"" + *v + "\"",
                "must be one of: none, warn, hold_baseline, controlled_sit, stim_off");
    }
  }
  if (auto v = t.string("flag", false)) {
    x.flag = safety::parse_flag_id(*v);
    if (!x.flag) t.problem("flag", "\"" + *v + "\"", "not a safety flag name (docs/scenarios.md)");
  }
  if (auto v = t.string("reason", false)) {
    x.reason = parse_reason_code(*v);
    if (!x.reason) {
      t.problem("reason", "\"" + *v + "\"", "not a reason code (docs/scenarios.md lists them)");
    }
  }
  x.upright = t.boolean("upright");
  if (auto v = t.string("subject_fault", false)) {
    if (v->empty()) {
      t.problem("subject_fault", "\"\"",
                "must be text the engine's message contains (e.g. \"MuJoCo\")");
    } else if (s.model != sim::SubjectModel::three_d) {
      t.problem("subject_fault", "\"" + *v + "\"",
                "only the 3-D subject has an engine that can fault: needs [scenario] model = "
                "\"3d\"");
    }
    x.subject_fault = *v;
  }
  if (!t.has("state") && !t.has("action") && !t.has("flag") && !t.has("reason") &&
      !t.has("upright") && !t.has("subject_fault")) {
    t.problem("state", "(missing)",
              "a within_s expectation needs a state, an action, a flag, a reason, upright or "
              "subject_fault");
  }
  s.expectations.push_back(std::move(x));
}

// Each element of an array of tables `name` (e.g. [[at]]), with its key path "name[i]".
template <class Fn>
void each_table(const toml::table& root, std::string_view name, Problems& p, Fn fn) {
  const toml::node* n = root.get(name);
  if (!n) return;
  const toml::array* a = n->as_array();
  if (!a) {
    p.add(std::string(name), render(*n), "must be an array of tables: [[" + std::string(name) + "]]");
    return;
  }
  for (std::size_t i = 0; i < a->size(); ++i) {
    const std::string path = fmt::format("{}[{}]", name, i + 1);
    if (const toml::table* t = a->get(i)->as_table()) {
      fn(*t, path);
    } else {
      p.add(path, render(*a->get(i)), "must be a table");
    }
  }
}

}  // namespace

std::string_view to_string(Invariant i) { return kInvariants[static_cast<std::size_t>(i)]; }

std::optional<Invariant> parse_invariant(std::string_view s) {
  for (std::size_t k = 0; k < std::size(kInvariants); ++k) {
    if (kInvariants[k] == s) return static_cast<Invariant>(k);
  }
  return std::nullopt;
}

std::optional<states::ReasonCode> parse_reason_code(std::string_view s) {
  // ReasonCode is a dense enum starting at none; to_string() says "?" past its end.
  for (std::uint16_t k = 0; k < 1024; ++k) {
    const auto code = static_cast<states::ReasonCode>(k);
    const std::string_view name = states::to_string(code);
    if (name == "?") break;
    if (name == s) return code;
  }
  return std::nullopt;
}

std::string Expectation::describe() const {
  if (!within) return "always " + std::string(to_string(invariant));
  std::string out = fmt::format("within [{:g}, {:g}] s:", to_seconds(from), to_seconds(to));
  if (state) out += " state " + std::string(states::to_string(*state));
  if (action) out += std::string(state ? "," : "") + " action " + std::string(safety::to_string(*action));
  if (flag) out += std::string(state || action ? "," : "") + " flag " + std::string(safety::to_string(*flag));
  if (reason) {
    out += std::string(state || action || flag ? "," : "") + " reason " +
           std::string(states::to_string(*reason));
  }
  if (upright) {
    out += std::string(state || action || flag || reason ? "," : "") +
           (*upright ? " subject upright" : " subject fallen");
  }
  if (subject_fault) {
    out += std::string(state || action || flag || reason || upright ? "," : "") +
           " subject fault \"" + *subject_fault + "\"";
  }
  return out;
}

std::vector<FaultSpec> Scenario::faults() const {
  std::vector<FaultSpec> out;
  for (const ScenarioEvent& e : events) {
    if (e.fault) out.push_back(*e.fault);
  }
  return out;
}

Scenario load_scenario(const fs::path& file) {
  Problems p(file.string());
  Scenario s;
  s.file = file;
  toml::table root;
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) {
    p.add("", file.string(), "scenario file does not exist or is not a regular file");
    p.throw_if_any();
  }
  try {
    root = toml::parse_file(file.string());
  } catch (const toml::parse_error& e) {
    std::ostringstream where;
    where << "not valid TOML: " << e.description() << " (line " << e.source().begin.line
          << ", column " << e.source().begin.column << ")";
    p.add("", "", where.str());
    p.throw_if_any();
  }
  for (auto&& [k, v] : root) {
    if (k.str() != "scenario" && k.str() != "at" && k.str() != "expect") {
      p.add(std::string(k.str()), render(v), "unknown key (allowed: [scenario], [[at]], [[expect]])");
    }
  }
  read_header(root, s, p);
  each_table(root, "at", p, [&](const toml::table& t, const std::string& path) {
    read_event(t, path, s, p);
  });
  each_table(root, "expect", p, [&](const toml::table& t, const std::string& path) {
    read_expectation(t, path, s, p);
  });
  if (!root.get("expect")) p.add("expect", "(missing)", "a scenario needs at least one [[expect]]");
  p.throw_if_any();
  std::stable_sort(s.events.begin(), s.events.end(),
                   [](const ScenarioEvent& a, const ScenarioEvent& b) { return a.t < b.t; });
  return s;
}

void check_scenario_model(const Scenario& s) {
  if (s.model == sim::SubjectModel::three_d) return;
  Problems p(s.file.string());
  const std::string why = fmt::format(
      "needs the 3-D subject (model 3d), which has a physics engine; this run's model is {}",
      sim::to_string(s.model));
  for (const ScenarioEvent& e : s.events) {
    if (e.fault && e.fault->target.device == sim::faults::TargetDevice::subject_engine) {
      p.add(e.key + ".fault", "\"" + e.fault->target.text + "\"", why);
    }
  }
  for (const Expectation& x : s.expectations) {
    if (x.subject_fault) p.add(x.key + ".subject_fault", "\"" + *x.subject_fault + "\"", why);
  }
  p.throw_if_any();
}

config::Profile load_scenario_profile(const Scenario& s) {
  std::string subject = s.subject;
  // A path is relative to the scenario file, so a scenario directory carries its profiles.
  const bool is_path = subject.find('/') != std::string::npos || subject.ends_with(".toml");
  if (is_path && fs::path(subject).is_relative()) subject = (s.file.parent_path() / subject).string();
  fs::path limits;
  if (s.limits) limits = s.limits->is_relative() ? s.file.parent_path() / *s.limits : *s.limits;
  config::Profile profile = config::load_profile_by_name(subject, limits);

  Problems p(s.file.string());
  for (const ScenarioEvent& e : s.events) {
    if (e.fault) {
      const std::string problem = sim::faults::check_against_profile(*e.fault, profile);
      if (!problem.empty()) p.add(e.key + ".fault", "\"" + e.fault->target.text + "\"", problem);
    }
    if (e.command && e.command->kind == states::Command::Kind::lean &&
        profile.find_posture(e.command->posture) == nullptr) {
      std::string known;
      for (const config::Posture& q : profile.postures) known += (known.empty() ? "" : ", ") + q.name;
      p.add(e.key + ".command", "\"" + e.command_text + "\"",
            "profile " + profile.subject.name + " has no posture '" + e.command->posture +
                "' (its postures: " + known + ")");
    }
  }
  p.throw_if_any();
  return profile;
}

}  // namespace stance::app
