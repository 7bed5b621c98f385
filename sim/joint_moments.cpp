#include "sim/joint_moments.hpp"

#include <cmath>
#include <numbers>

namespace stance::sim {

namespace {
constexpr double kDeg = 180.0 / std::numbers::pi;
}

void add_muscle_moments(const MuscleBank& muscles, const JointKinematics& k, JointMoments& out) {
  for (const MuscleUnit& u : muscles.units()) {
    const double drive = u.drive();
    if (drive <= 0.0) continue;
    const auto side = static_cast<std::size_t>(u.side);
    for (std::size_t a = 0; a < u.group->action_count; ++a) {
      const MuscleAction& act = u.group->actions[a];
      const auto dof = static_cast<std::size_t>(act.dof);
      const bool positive = act.max_moment_nm > 0.0;
      const double sign = positive ? 1.0 : -1.0;
      // A muscle pulling the DOF's positive way is stretched when the angle goes negative.
      const double lengthening = -sign * k.angle[side][dof];
      const double shortening_rate = sign * k.rate[side][dof];
      out.moment[side][dof] += drive * act.max_moment_nm * u.share *
                               u.angle_curves[a].factor(lengthening) *
                               moment_velocity_factor(shortening_rate);
    }
  }
}

double passive_ankle_pf(double pf_rad, double pf_rate) {
  // Riener & Edrich 1999, ankle, knee extended: plantarflexion angle (deg) positive,
  // plantarflexion moment positive; ~6 N*m of plantarflexion at neutral (the gastrocnemius is
  // stretched over the straight knee), zero near 18 deg of plantarflexion.
  const double a = pf_rad * kDeg;
  const double elastic = std::exp(2.1016 - 0.0843 * a) - std::exp(-7.9763 + 0.1949 * a) - 1.792;
  return elastic - 1.5 * pf_rate;
}

double passive_hip_ext(double ext_rad, double ext_rate) {
  // Riener & Edrich 1999, hip, knee extended: flexion angle (deg) and flexion moment positive.
  const double flexion = -ext_rad * kDeg;
  const double flexion_moment =
      std::exp(1.4655 - 0.0750 * flexion) - std::exp(1.3403 + 0.0305 * flexion) + 8.072;
  // End-range stop past full extension (anterior capsule and iliofemoral ligament, plus the
  // lumbar spine lumped into this joint). People with SCI who sit all day commonly have hip
  // flexion contractures (reduced extension range), and seed 001 §1 describes maximal hip and
  // trunk extensor stimulation producing "the nominal upright posture with the head, trunk,
  // pelvis and legs aligned vertically", not a backward fold: so the stop is stiff from full
  // extension on (assumed: 2 (e^u - 1 - u) N*m per hip with u = ext / 0.05 rad: 10 N*m at
  // 6 deg, 38 at 9 deg; value and slope are zero at full extension, so no kink).
  const double u = ext_rad / 0.05;
  const double stop = ext_rad > 0.0 ? 2.0 * (std::exp(u) - 1.0 - u) : 0.0;
  return -flexion_moment - stop - 2.0 * ext_rate;
}

double passive_knee_flexion_change(double flexion_rad) {
  // Riener & Edrich 1999, knee, ankle and hip at neutral: flexion moment at `flexion` minus at
  // full extension (the lock's requirement already includes the passive moment there).
  const auto flexion_moment = [](double k) {
    return std::exp(1.800 - 0.0352 * k) - std::exp(-3.971 + 0.0495 * k) - 4.820 +
           std::exp(2.220 - 0.150 * k);
  };
  return flexion_moment(flexion_rad * kDeg) - flexion_moment(0.0);
}

double passive_hip_abd(double abd_rad, double abd_rate) {
  const double stops = -0.03 * std::exp(14.94 * (abd_rad - 0.5)) +
                       0.03 * std::exp(-14.94 * (abd_rad + 0.5));
  return stops - 60.0 * abd_rad - 3.0 * abd_rate;
}

double passive_ankle_coronal(double tilt_rad, double tilt_rate) {
  // Subtalar end-range stops at +-0.65 rad (Falisse et al. 2019 coefficients) and the loaded
  // foot's roll stiffness near neutral: a foot carrying half the body weight (~330 N) whose
  // CoP moves ~1 cm across its ~9 cm width per degree of leg tilt resists with ~190 N*m/rad;
  // we take about half, 100 N*m/rad (assumed).
  const double stops = -60.21 * std::exp(16.32 * (tilt_rad - 0.65)) +
                       60.21 * std::exp(-16.32 * (tilt_rad + 0.65));
  return stops - 100.0 * tilt_rad - 2.0 * tilt_rate;
}

}  // namespace stance::sim
