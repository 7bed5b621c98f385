#include "sim/fault_injection/subject_engine_fault.hpp"

#include <limits>
#include <stdexcept>

#include <fmt/format.h>
#include <mujoco/mujoco.h>

#include "sim/mujoco/mujoco_subject.hpp"

namespace stance::sim::faults {

std::string check_engine_target(const FaultSpec& spec, const Subject& subject) {
  if (spec.target.device != TargetDevice::subject_engine) return {};
  if (subject.model() == SubjectModel::three_d &&
      dynamic_cast<const MujocoSubject*>(&subject) != nullptr) {
    return {};
  }
  return fmt::format(
      "'{}' corrupts the 3-D subject's physics engine; this run's subject is {}, which has no "
      "engine (select model 3d: [scenario] model = \"3d\" or --model 3d)",
      spec.target.text.empty() ? std::string(to_string(spec.target.device)) : spec.target.text,
      to_string(subject.model()));
}

bool engine_integrating(const Subject& subject) {
  return subject.model() == SubjectModel::three_d && subject.truth().phase == SubjectPhase::standing;
}

void corrupt_engine_state(const FaultSpec& spec, Subject& subject) {
  if (const std::string problem = check_engine_target(spec, subject); !problem.empty()) {
    throw std::invalid_argument("fault injection: " + problem);
  }
  if (spec.mode != Mode::nan) {
    throw std::invalid_argument(fmt::format("fault injection: subject_engine does not take mode '{}'",
                                            to_string(spec.mode)));
  }
  auto& engine = dynamic_cast<MujocoSubject&>(subject);
  const mjModel* model = engine.engine_model_ptr();
  mjData* data = engine.engine_data_for_fault_injection();
  for (int i = 0; i < model->nv; ++i) data->qvel[i] = std::numeric_limits<double>::quiet_NaN();
}

}  // namespace stance::sim::faults
