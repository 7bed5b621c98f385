#include "sim/make_subject.hpp"

#include <stdexcept>

#include "sim/world.hpp"

namespace stance::sim {

std::unique_ptr<Subject> make_subject(const config::Profile& profile, const SimOptions& options) {
  switch (options.model) {
    case SubjectModel::two_plane: return std::make_unique<World>(profile, options);
    case SubjectModel::three_d: break;
  }
  throw std::invalid_argument("simulated subject: model '" +
                              std::string(to_string(options.model)) + "' is not available");
}

}  // namespace stance::sim
