#include "app/check_config_command.hpp"

#include <cstdio>
#include <stdexcept>
#include <string>

#include "config/load.hpp"
#include "sim/make_subject.hpp"

namespace stance::app {

namespace {

// The subject's own checks are the ones it applies when it is built (sim::make_subject), so
// check-config and a session cannot disagree. They throw std::invalid_argument naming the key
// ("subject.height_m: ...") or what else the rung cannot build from.
std::optional<std::string> subject_refusal(const config::Profile& p, sim::SubjectModel model) {
  sim::SimOptions options;
  options.model = model;
  try {
    (void)sim::make_subject(p, options);
  } catch (const std::invalid_argument& e) {
    return std::string(e.what());
  }
  return std::nullopt;
}

}  // namespace

int check_config(const std::string& profile, const std::string& limits_file,
                 std::optional<sim::SubjectModel> model) {
  try {
    const config::Profile p = config::load_profile_by_name(profile, limits_file);
    if (model) {
      if (const auto refusal = subject_refusal(p, *model)) {
        const std::string name(sim::to_string(*model));
        std::fprintf(stderr, "%s: %s\n", p.source_file.c_str(), refusal->c_str());
        std::fprintf(stderr,
                     "REJECTED for --model %s: the %s simulated subject cannot be built from it\n",
                     name.c_str(), name.c_str());
        return 2;
      }
    }
    std::printf("%s", config::describe(p).c_str());
    if (model) {
      std::printf("OK: %s is valid; the %s simulated subject builds from it\n",
                  p.source_file.c_str(), std::string(sim::to_string(*model)).c_str());
    } else {
      std::printf("OK: %s is valid\n", p.source_file.c_str());
    }
    return 0;
  } catch (const config::ConfigError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    std::fprintf(stderr, "REJECTED: %zu problem(s)\n", e.problems().size());
    return 2;
  }
}

}  // namespace stance::app
