// The sidecar SESSION.csv.json of a --record file (app/recording_file.hpp): written
// atomically when the recording starts, read back with every key checked.
#include <fcntl.h>
#include <unistd.h>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <system_error>

#include "app/recording_file.hpp"

namespace stance::app {

namespace {

using nlohmann::json;

constexpr int kSidecarFormat = 1;

// Writes `text` to `path` through a temporary file beside it: a reader (or a session that
// crashes right after) sees the whole file or none, never half of one.
void write_file_atomically(const std::filesystem::path& path, const std::string& text) {
  std::filesystem::path temporary = path;
  temporary += ".tmp";
  const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) {
    throw std::runtime_error(fmt::format("cannot write recording sidecar '{}': {}", path.string(),
                                         std::strerror(errno)));
  }
  std::size_t written = 0;
  int error = 0;
  while (written < text.size()) {
    const ssize_t n = ::write(fd, text.data() + written, text.size() - written);
    if (n < 0) {
      if (errno == EINTR) continue;
      error = errno;
      break;
    }
    written += static_cast<std::size_t>(n);
  }
  // fsync: the sidecar describes a session that may end in a power cut; it must be on disk
  // before the rename makes it visible.
  if (error == 0 && ::fsync(fd) != 0) error = errno;
  if (::close(fd) != 0 && error == 0) error = errno;
  if (error == 0 && std::rename(temporary.c_str(), path.c_str()) != 0) error = errno;
  if (error != 0) {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    throw std::runtime_error(fmt::format("cannot write recording sidecar '{}': {}", path.string(),
                                         std::strerror(error)));
  }
}

std::string read_file(const std::filesystem::path& path, const char* what) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw RecordingError(fmt::format("{}: cannot open {}: {}", path.string(), what,
                                     std::strerror(errno)));
  }
  std::string bytes;
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  in.seekg(0, std::ios::beg);
  if (size > 0) {
    bytes.resize(static_cast<std::size_t>(size));
    in.read(bytes.data(), size);
  }
  if (!in) throw RecordingError(fmt::format("{}: cannot read {}", path.string(), what));
  return bytes;
}

const json& required_key(const json& doc, const std::filesystem::path& file, const char* key) {
  const auto it = doc.find(key);
  if (it == doc.end()) {
    throw RecordingError(fmt::format("{}: no \"{}\" key", file.string(), key));
  }
  return *it;
}

std::string required_string(const json& doc, const std::filesystem::path& file, const char* key) {
  const json& v = required_key(doc, file, key);
  if (!v.is_string()) {
    throw RecordingError(fmt::format("{}: \"{}\" must be a string, not {}", file.string(), key,
                                     v.dump()));
  }
  return v.get<std::string>();
}

// "model" and "mjcf" (after "drivers", which decides what an absent "model" means).
void read_model(const json& doc, const std::filesystem::path& file, RecordingSidecar& s) {
  const auto model = doc.find("model");
  if (model == doc.end()) {
    // A format-1 sidecar from before the key: every simulated session then ran rung 1.
    if (s.drivers == "sim") s.model = sim::SubjectModel::two_plane;
  } else {
    if (model->is_string()) s.model = sim::parse_subject_model(model->get<std::string>());
    if (!s.model && !model->is_null()) {
      throw RecordingError(fmt::format(
          "{}: \"model\" must be \"two-plane\", \"3d\" or null (hardware), not {}",
          file.string(), model->dump()));
    }
    // The simulated subject's model is known exactly when it ran in this process.
    if (s.model.has_value() != (s.drivers == "sim")) {
      throw RecordingError(fmt::format(
          "{}: \"model\" is {} but \"drivers\" is \"{}\" (a \"sim\" recording names its "
          "model, a \"can\" one has null)",
          file.string(), model->dump(), s.drivers));
    }
  }
  const auto mjcf = doc.find("mjcf");
  if (s.model == sim::SubjectModel::three_d) {
    if (mjcf == doc.end()) {
      throw RecordingError(fmt::format(
          "{}: no \"mjcf\" key (a model \"3d\" recording keeps the engine's model text)",
          file.string()));
    }
    if (!mjcf->is_string() || mjcf->get<std::string>().empty()) {
      throw RecordingError(fmt::format("{}: \"mjcf\" must be the MJCF text, not {}",
                                       file.string(), mjcf->dump().substr(0, 40)));
    }
    s.mjcf = mjcf->get<std::string>();
  } else if (mjcf != doc.end()) {
    throw RecordingError(fmt::format(
        "{}: \"mjcf\" belongs to a model \"3d\" recording only; \"model\" is {}",
        file.string(), model == doc.end() ? std::string("absent") : model->dump()));
  }
}

bool is_lower_hex_sha256(const std::string& s) {
  return s.size() == 64 && std::all_of(s.begin(), s.end(), [](char c) {
           return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f');
         });
}

}  // namespace

std::filesystem::path sidecar_path(const std::filesystem::path& csv) {
  std::filesystem::path p = csv;
  p += ".json";
  return p;
}

void write_sidecar(const std::filesystem::path& csv, const RecordingSidecar& sidecar) {
  // What read_sidecar would refuse is never written: a recording whose provenance cannot be
  // read back could not be replayed or rebuilt.
  if (sidecar.model.has_value() != (sidecar.drivers == "sim")) {
    throw std::invalid_argument(fmt::format(
        "recording sidecar '{}': a \"sim\" recording names its subject model, a \"can\" one "
        "has none (drivers \"{}\", model {})",
        sidecar_path(csv).string(), sidecar.drivers,
        sidecar.model ? std::string(sim::to_string(*sidecar.model)) : "none"));
  }
  if ((sidecar.model == sim::SubjectModel::three_d) == sidecar.mjcf.empty()) {
    throw std::invalid_argument(fmt::format(
        "recording sidecar '{}': the engine's model text (mjcf) is kept exactly for model 3d",
        sidecar_path(csv).string()));
  }
  json doc;
  doc["format"] = sidecar.format;
  doc["stance_version"] = sidecar.stance_version;
  doc["seed"] = sidecar.seed ? json(*sidecar.seed) : json(nullptr);
  doc["command_line"] = sidecar.command_line;
  doc["subject"] = sidecar.subject;
  doc["identity_hash"] = sidecar.identity_hash;
  doc["drivers"] = sidecar.drivers;
  doc["model"] = sidecar.model ? json(std::string(sim::to_string(*sidecar.model))) : json(nullptr);
  if (sidecar.model == sim::SubjectModel::three_d) doc["mjcf"] = sidecar.mjcf;
  write_file_atomically(sidecar_path(csv), doc.dump(2) + "\n");
}

RecordingSidecar read_sidecar(const std::filesystem::path& csv) {
  const std::filesystem::path file = sidecar_path(csv);
  if (!std::filesystem::exists(file)) {
    throw RecordingError(fmt::format(
        "{}: no sidecar {} (every --record writes one when the recording starts; without it "
        "the recording's subject and seed are unknown)",
        csv.string(), file.string()));
  }
  const std::string text = read_file(file, "the recording sidecar");
  json doc;
  try {
    doc = json::parse(text);
  } catch (const json::parse_error& e) {
    throw RecordingError(fmt::format("{}: not valid JSON: {}", file.string(), e.what()));
  }
  if (!doc.is_object()) {
    throw RecordingError(fmt::format("{}: must be a JSON object", file.string()));
  }

  RecordingSidecar s;
  const json& format = required_key(doc, file, "format");
  if (!format.is_number_integer()) {
    throw RecordingError(fmt::format("{}: \"format\" must be an integer, not {}", file.string(),
                                     format.dump()));
  }
  if (format.get<long long>() != kSidecarFormat) {
    throw RecordingError(fmt::format("{}: \"format\" is {}; this stance reads format {} only",
                                     file.string(), format.dump(), kSidecarFormat));
  }
  s.format = kSidecarFormat;
  s.stance_version = required_string(doc, file, "stance_version");
  const json& seed = required_key(doc, file, "seed");
  if (seed.is_number_unsigned()) {
    s.seed = seed.get<std::uint64_t>();
  } else if (!seed.is_null()) {
    throw RecordingError(fmt::format(
        "{}: \"seed\" must be a non-negative integer or null (hardware), not {}", file.string(),
        seed.dump()));
  }
  s.command_line = required_string(doc, file, "command_line");
  s.subject = required_string(doc, file, "subject");
  s.identity_hash = required_string(doc, file, "identity_hash");
  if (!is_lower_hex_sha256(s.identity_hash)) {
    throw RecordingError(fmt::format(
        "{}: \"identity_hash\" must be 64 lower-case hex digits (SHA-256), not \"{}\"",
        file.string(), s.identity_hash));
  }
  s.drivers = required_string(doc, file, "drivers");
  if (s.drivers != "sim" && s.drivers != "can") {
    throw RecordingError(fmt::format("{}: \"drivers\" must be \"sim\" or \"can\", not \"{}\"",
                                     file.string(), s.drivers));
  }
  read_model(doc, file, s);
  return s;
}

}  // namespace stance::app
