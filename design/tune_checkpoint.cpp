#include "design/tune_checkpoint.hpp"

#include <nlohmann/json.hpp>

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <system_error>

namespace stance::design {

namespace {
constexpr const char* kFormat = "stance-design tune checkpoint 1";
}

void write_file_atomically(const std::filesystem::path& file, const std::string& text) {
  std::filesystem::path tmp = file;
  tmp += ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write " + tmp.string());
    out << text;
    out.flush();
    if (!out) throw std::runtime_error("cannot write " + tmp.string());
  }
  std::error_code ec;
  std::filesystem::rename(tmp, file, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    throw std::runtime_error("cannot rename " + tmp.string() + " to " + file.string());
  }
}

void write_checkpoint(const std::filesystem::path& file, const Checkpoint& c) {
  // nlohmann writes doubles shortest-round-trip: the population reads back bit for bit.
  nlohmann::json j;
  j["format"] = kFormat;
  j["identity"] = c.identity;
  j["generation"] = c.generation;
  j["population_x"] = c.population_x;
  j["population_f"] = c.population_f;
  j["log_x"] = c.log.x;
  j["log_f"] = c.log.f;
  write_file_atomically(file, j.dump() + "\n");
}

std::optional<Checkpoint> read_checkpoint(const std::filesystem::path& file) {
  if (!std::filesystem::exists(file)) return std::nullopt;
  std::ifstream in(file, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  try {
    const nlohmann::json j = nlohmann::json::parse(text.str());
    if (j.at("format").get<std::string>() != kFormat) {
      throw std::runtime_error("format is not '" + std::string(kFormat) + "'");
    }
    Checkpoint c;
    c.identity = j.at("identity").get<std::string>();
    c.generation = j.at("generation").get<std::size_t>();
    c.population_x = j.at("population_x").get<std::vector<pagmo::vector_double>>();
    c.population_f = j.at("population_f").get<std::vector<double>>();
    c.log.x = j.at("log_x").get<std::vector<pagmo::vector_double>>();
    c.log.f = j.at("log_f").get<std::vector<double>>();
    if (c.population_x.size() != c.population_f.size() || c.log.x.size() != c.log.f.size() ||
        c.population_x.empty()) {
      throw std::runtime_error("population or log sizes do not match");
    }
    return c;
  } catch (const std::exception& e) {
    throw std::runtime_error(file.string() + ": not a tune checkpoint (" + e.what() + ")");
  }
}

}  // namespace stance::design
