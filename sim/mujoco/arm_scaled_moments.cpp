#include "sim/mujoco/arm_scaled_moments.hpp"

#include <stdexcept>

namespace stance::sim::mujoco {

ArmScaledMoments::ArmScaledMoments(const MuscleBank& muscles) {
  ratios_.resize(muscles.size());
  for (std::size_t i = 0; i < muscles.size(); ++i) {
    const MuscleGroup& g = *muscles[i].group;
    for (std::size_t a = 0; a < g.action_count; ++a) {
      if (const MomentArmCurve* curve = moment_arm_curve(g.abbrev, g.actions[a].dof)) {
        ratios_[i][a] = ArmRatio(*curve);
      }
    }
  }
}

void ArmScaledMoments::add(const MuscleBank& muscles, const JointKinematics& k,
                           JointMoments& out) const {
  if (muscles.size() != ratios_.size()) {
    throw std::logic_error("3-D subject: the muscle moment arms were built for another bank");
  }
  for (std::size_t i = 0; i < muscles.size(); ++i) {
    const MuscleUnit& u = muscles[i];
    const double drive = u.drive();
    if (drive <= 0.0) continue;
    const auto side = static_cast<std::size_t>(u.side);
    for (std::size_t a = 0; a < u.group->action_count; ++a) {
      const MuscleAction& act = u.group->actions[a];
      const auto dof = static_cast<std::size_t>(act.dof);
      const double sign = act.max_moment_nm > 0.0 ? 1.0 : -1.0;
      const double angle = k.angle[side][dof];
      const double ratio = ratios_[i][a].at(angle);
      // As add_muscle_moments: a muscle pulling the DOF's positive way is stretched when the
      // angle goes negative; its shortening rate is the joint's times the arm's ratio.
      const double lengthening = -sign * angle;
      const double shortening_rate = sign * ratio * k.rate[side][dof];
      out.moment[side][dof] += drive * act.max_moment_nm * u.share *
                               u.angle_curves[a].factor(lengthening) *
                               moment_velocity_factor(shortening_rate) * ratio;
    }
  }
}

}  // namespace stance::sim::mujoco
