#include "telemetry/telemetry_config.hpp"

#include <toml++/toml.h>

#include <cmath>
#include <set>
#include <sstream>

#include "config/load.hpp"
#include "telemetry/security.hpp"

namespace stance::telemetry {

namespace fs = std::filesystem;
using config::ConfigError;
using config::ConfigProblem;

std::string to_string(Transport t) {
  switch (t) {
    case Transport::builtin: return "builtin";
    case Transport::shm: return "shm";
    case Transport::udp: return "udp";
    case Transport::loopback: return "loopback";
  }
  return "unknown";
}

std::optional<Transport> parse_transport(const std::string& s) {
  for (Transport t : {Transport::builtin, Transport::shm, Transport::udp, Transport::loopback}) {
    if (s == to_string(t)) return t;
  }
  return std::nullopt;
}

namespace {

std::string render(const toml::node& node) {
  std::ostringstream out;
  if (const auto* s = node.as_string()) {
    out << '"' << s->get() << '"';
  } else if (node.is_table()) {
    out << "(table)";
  } else if (node.is_array()) {
    out << "(array)";
  } else {
    node.visit([&out](const auto& v) { out << v; });
  }
  return out.str();
}

// Reads one table, collecting every problem (the config room's style: fix them in one pass).
class Reader {
 public:
  Reader(const toml::table& table, std::string path, std::string file,
         std::vector<ConfigProblem>& problems, const std::set<std::string>& allowed)
      : table_(table), path_(std::move(path)), file_(std::move(file)), problems_(problems) {
    for (const auto& [key, value] : table_) {
      if (!allowed.contains(std::string(key.str()))) {
        add(std::string(key.str()), render(value),
            "unknown key (allowed: " + join(allowed) + ")");
      }
    }
  }

  void add(const std::string& key, const std::string& value, const std::string& rule) {
    problems_.push_back({file_, path_ + "." + key, value, rule});
  }

  void boolean(const char* key, bool& out) {
    if (const toml::node* n = table_.get(key)) {
      if (const auto* b = n->as_boolean()) out = b->get();
      else add(key, render(*n), "must be true or false");
    }
  }
  void string(const char* key, std::string& out) {
    if (const toml::node* n = table_.get(key)) {
      if (const auto* s = n->as_string()) out = s->get();
      else add(key, render(*n), "must be a string");
    }
  }
  void integer(const char* key, long long lo, long long hi, auto& out) {
    if (const toml::node* n = table_.get(key)) {
      const auto* i = n->as_integer();
      if (!i || i->get() < lo || i->get() > hi) {
        add(key, render(*n), "must be an integer in [" + std::to_string(lo) + ", " +
                                 std::to_string(hi) + "]");
      } else {
        out = static_cast<std::remove_reference_t<decltype(out)>>(i->get());
      }
    }
  }
  void number(const char* key, double lo, double hi, double& out) {
    if (const toml::node* n = table_.get(key)) {
      const std::optional<double> v = n->value<double>();
      if (!v || !std::isfinite(*v) || *v < lo || *v > hi || n->is_string()) {
        std::ostringstream rule;
        rule << "must be a number in [" << lo << ", " << hi << "]";
        add(key, render(*n), rule.str());
      } else {
        out = *v;
      }
    }
  }
  const toml::table* table(const char* key) {
    const toml::node* n = table_.get(key);
    if (n && !n->is_table()) add(key, render(*n), "must be a table");
    return n ? n->as_table() : nullptr;
  }

 private:
  static std::string join(const std::set<std::string>& keys) {
    std::string s;
    for (const std::string& k : keys) s += (s.empty() ? "" : ", ") + k;
    return s;
  }

  const toml::table& table_;
  std::string path_;
  std::string file_;
  std::vector<ConfigProblem>& problems_;
};

}  // namespace

TelemetryConfig load_telemetry_config(const fs::path& file) {
  TelemetryConfig c;
  c.source_file = file.string();
  std::vector<ConfigProblem> problems;
  toml::table root;
  try {
    root = toml::parse_file(file.string());
  } catch (const toml::parse_error& e) {
    std::ostringstream where;
    where << "line " << e.source().begin.line;
    throw ConfigError({{file.string(), where.str(), "", std::string(e.description())}});
  }
  const toml::table* t = root["telemetry"].as_table();
  if (!t) throw ConfigError({{file.string(), "telemetry", "(missing)", "a [telemetry] table"}});

  Reader r(*t, "telemetry", file.string(), problems,
           {"enabled", "domain_id", "transport", "interface", "decimation", "queue_capacity",
            "event_history", "display_rate_hz", "jpeg_rate_hz", "jpeg_quality", "jpeg_size_px",
            "allow_remote_commands", "security"});
  r.boolean("enabled", c.enabled);
  r.integer("domain_id", 0, kMaxDomainId, c.participant.domain_id);
  std::string transport = to_string(c.participant.transport);
  r.string("transport", transport);
  if (const std::optional<Transport> tr = parse_transport(transport)) {
    c.participant.transport = *tr;
  } else {
    r.add("transport", '"' + transport + '"', "must be one of builtin, shm, udp, loopback");
  }
  r.string("interface", c.participant.interface);
  r.integer("decimation", 1, 1000, c.decimation);
  r.integer("queue_capacity", 2, 1 << 20, c.queue_capacity);
  r.integer("event_history", 1, 10000, c.event_history);
  r.number("display_rate_hz", 1.0, 240.0, c.display_rate_hz);
  r.number("jpeg_rate_hz", 0.0, 30.0, c.jpeg_rate_hz);
  r.integer("jpeg_quality", 1, 100, c.jpeg_quality);
  r.integer("jpeg_size_px", 64, 4096, c.jpeg_size_px);
  r.boolean("allow_remote_commands", c.allow_remote_commands);
  if (const toml::table* s = r.table("security")) {
    Reader sr(*s, "telemetry.security", file.string(), problems, {"directory"});
    std::string dir;
    sr.string("directory", dir);
    if (!dir.empty()) {
      const fs::path p(dir);
      c.participant.security.directory = p.is_absolute() ? p : file.parent_path() / p;
    }
  }
  if (!problems.empty()) throw ConfigError(std::move(problems));
  return c;
}

TelemetryConfig load_default_telemetry_config() {
  const fs::path file = config::default_config_dir() / "telemetry.toml";
  std::error_code ec;
  if (fs::is_regular_file(file, ec)) return load_telemetry_config(file);
  return TelemetryConfig{};
}

namespace {

void participant_problems(const ParticipantConfig& p, const std::string& file,
                          std::vector<ConfigProblem>& problems) {
  if (p.domain_id < 0 || p.domain_id > kMaxDomainId) {
    problems.push_back({file, "telemetry.domain_id", std::to_string(p.domain_id),
                        "must be in [0, " + std::to_string(kMaxDomainId) + "]"});
  }
  if (p.transport == Transport::udp && p.interface.empty()) {
    problems.push_back({file, "telemetry.interface", "\"\"",
                        "transport = \"udp\" needs the network interface to use, e.g. \"eth0\""});
  }
  if (p.security.enabled()) {
    for (const std::string& problem : security_problems(p.security.directory)) {
      problems.push_back(
          {file, "telemetry.security.directory", p.security.directory.string(), problem});
    }
  }
}

}  // namespace

void validate_participant(const ParticipantConfig& participant, const std::string& source) {
  std::vector<ConfigProblem> problems;
  participant_problems(participant, source, problems);
  if (!problems.empty()) throw ConfigError(std::move(problems));
}

void validate(const TelemetryConfig& c, double control_rate_hz) {
  const std::string file = c.source_file.empty() ? "(command line)" : c.source_file;
  std::vector<ConfigProblem> problems;
  participant_problems(c.participant, file, problems);
  if (c.enabled && c.decimation >= 1) {
    const double rate = control_rate_hz / c.decimation;
    if (rate < kMinTelemetryRateHz) {
      std::ostringstream v, rule;
      v << c.decimation;
      rule << "control rate " << control_rate_hz << " Hz / decimation gives " << rate
           << " Hz; rt/stance/telemetry must run at " << kMinTelemetryRateHz << " Hz or more";
      problems.push_back({file, "telemetry.decimation", v.str(), rule.str()});
    }
  }
  if (c.allow_remote_commands && !c.participant.security.enabled()) {
    problems.push_back(
        {file, "telemetry.allow_remote_commands", "true",
         "remote commanding requires DDS Security (authentication, access control, "
         "encryption): set telemetry.security.directory (or --security DIR) to an identity "
         "made by scripts/security/make-lab-pki; refusing to start"});
  }
  if (c.allow_remote_commands && !c.enabled) {
    problems.push_back({file, "telemetry.allow_remote_commands", "true",
                        "remote commanding needs telemetry enabled (it shares the participant)"});
  }
  if (!problems.empty()) throw ConfigError(std::move(problems));
}

}  // namespace stance::telemetry
