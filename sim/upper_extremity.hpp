#pragma once
// The subject's arms on the walker: the upper-extremity model of seed 000
// (000_cc065218b069bf0a.txt) §II.E, eq 3 — a PID on the shoulder position error with a 100 ms
// pure delay and muscle activation dynamics — made stable for a two-plane model, plus the
// steady share of body weight the subject leans on the walker.
//
// Why not seed 000's gains as they are (Kp 327 N/m, Ki 37 N/(m s), Kd 719 N s/m, §III.C):
// at the shoulders of a ~70 kg subject the body is an inverted pendulum of effective mass
// I_ankle / h_shoulder^2 ~ 35 kg, and Kd 719 through a 100 ms delay has a loop gain
// Kd * delay / m ~ 2 at the derivative's crossover — past the phase the delay leaves, so the
// arms ring or limit-cycle (an independent two-plane model of this setup did). Seed 000's 3-D
// model had its own intrinsic damping; ours gets it explicitly. Chosen here:
// - the delayed voluntary PID keeps seed 000's Kp and Ki, with Kd cut to 100 N s/m
//   (delay * Kd / m ~ 0.3);
// - a non-delayed intrinsic arm impedance (muscle stiffness and damping of the arms holding
//   the handles): 100 N/m and 40 N s/m, at the low end of human arm endpoint stiffness
//   (hundreds of N/m) and damping (tens of N s/m) measured by Perreault, Kirsch & Crago
//   2001-2004 (Exp Brain Res 141:312; J Neurophysiol 91:2001), because of the limit below.
// - force capped at 30 % of body weight horizontally: seed 000 §III.C cites 3-55 % (17 %
//   average) arm support in users of implanted FNS standing systems (its ref [37]).
// The tests check the result: small steady force in quiet standing, a damped response to a
// pull.
//
// Reference: the subjects held each posture by matching their CoP (the display's green
// circle) to the target (blue circle) "with the help of the display and their arms" (seed 001
// §2.6.1). So:
// - the proportional, derivative and intrinsic terms act on the shoulders' offset from the
//   reference posture, the static standing posture the world solves for each target (CoP on
//   the target with the muscles as they are and the arms carrying the rest; see
//   world_posture.cpp), measured as the centre of mass offset scaled to shoulder height
//   (leaning the body about the ankles moves the shoulders by that ratio), so the arms resist
//   motion without fighting the shape the muscles give the body;
// - the integral term acts on the displayed CoP's offset from that posture's CoP (the target,
//   or as close as the subject gets; same scaling): what
//   the subject corrects by watching the display. An integral on the shoulder position instead
//   would clamp the centre of mass, and with the feet fixed the CoP is then set by the ankle
//   moment alone, so a CoP controller adding plantarflexion for a forward CoP would only move
//   the CoP further forward (positive feedback through the arms).
// The integral leaks (time constant leak_s) toward the steady load of the reference posture:
// the subject drifts back to their habitual arm load rather than integrating forever. Without
// the leak the arms' integral and a CoP controller's integral (seed 001 eq 7) would act on the
// same error, leaving the split of effort between them free to wander.
// The arms must stay softer than the body's weight shift (z_shoulder * K_arm < body weight
// per unit centre-of-mass displacement, ~470 N/m here; we have 427) or their own force,
// applied above the centre of mass, moves the CoP opposite to the body and reverses that
// integral's sign (a rightward pull would then move the CoP left).
#include <vector>

#include "config/profile.hpp"
#include "core/geometry.hpp"

namespace stance::sim {

struct UpperExtremityParams {
  double delay_s = 0.100;  // seed 000 §II.E
  double kp = 327.0;       // N/m, seed 000 §III.C
  double ki = 37.0;        // N/(m s), seed 000 §III.C
  double kd = 100.0;       // N s/m (seed 000: 719, see above)
  double intrinsic_k = 100.0;  // N/m
  double intrinsic_b = 40.0;   // N s/m
  double activation_s = 0.040;  // the arm muscles' force activation (seed 000: "muscle force
                                // activation delays"), as for the leg muscles
  double max_force_fraction_bw = 0.30;
  // Steady vertical support through the arms, fraction of body weight: seed 001's subjects
  // stood "with minimal bodyweight placed on the UEs" (§2.2); 5 %.
  double support_fraction_bw = 0.05;
  double leak_s = 5.0;  // see above; seed 001 spaced its pulls 5 s apart (§2.6.2)
  // The subject moves to a new reference posture with a lag (first-order), s.
  double target_follow_s = 0.3;
};

// The profile's [upper_extremity] parameters over the defaults above (the rest stay).
UpperExtremityParams upper_extremity_params(const config::UpperExtremityModel& model);

class UpperExtremity {
 public:
  // Throws std::invalid_argument for a non-positive dt, delay < 0 or negative gains.
  UpperExtremity(const UpperExtremityParams& params, double body_weight_n, double dt_s);

  // One physics step. `error` and `error_rate`: the shoulder position error (current minus
  // reference, x and y, m and m/s); `cop_error`: the displayed CoP's offset from the target,
  // scaled to the shoulders (m). Returns the horizontal force on the subject, N.
  Vec2 step(Vec2 error, Vec2 error_rate, Vec2 cop_error);

  // Puts the controller in the steady state that gives `force` at shoulder error `error`
  // with no motion (the arms took up the load during the sit-to-stand transfer).
  void hold(Vec2 force, Vec2 error);
  void reset() { hold({}, {}); }
  // The steady load of a new reference posture (force at shoulder error `error`, at rest),
  // which the integral leaks toward, without disturbing the present state.
  void set_steady(Vec2 force, Vec2 error);

  Vec2 force() const { return force_; }
  double max_force_n() const { return max_force_n_; }
  double support_n() const { return support_n_; }  // full steady vertical support
  const UpperExtremityParams& params() const { return params_; }

 private:
  UpperExtremityParams params_;
  double dt_s_;
  double activation_alpha_ = 0.0;  // 1 - exp(-dt / activation_s): fixed with the step
  double max_force_n_;
  double support_n_;
  std::vector<Vec2> delay_line_;  // voluntary command, one per physics step
  std::size_t head_ = 0;
  Vec2 integral_{};  // of the CoP error, m s
  Vec2 steady_integral_{};  // what it leaks toward
  Vec2 voluntary_{};  // after activation dynamics
  Vec2 force_{};
};

}  // namespace stance::sim
