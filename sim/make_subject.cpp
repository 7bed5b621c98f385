#include "sim/make_subject.hpp"

#include "sim/mujoco/mujoco_subject.hpp"
#include "sim/world.hpp"

namespace stance::sim {

std::unique_ptr<Subject> make_subject(const config::Profile& profile, const SimOptions& options) {
  switch (options.model) {
    case SubjectModel::two_plane: return std::make_unique<World>(profile, options);
    case SubjectModel::three_d: return std::make_unique<MujocoSubject>(profile, options);
  }
  return std::make_unique<World>(profile, options);
}

}  // namespace stance::sim
