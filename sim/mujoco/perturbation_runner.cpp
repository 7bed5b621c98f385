#include "sim/mujoco/perturbation_runner.hpp"

#include <cmath>
#include <exception>
#include <stdexcept>
#include <thread>

#include "core/units.hpp"

namespace stance::sim {

namespace {

PerturbationOutcome run_one(const MujocoSubject& settled, const config::Perturbation& p,
                            double recovery_s, const std::vector<safety::ChannelCommand>& stim,
                            Nanos tick) {
  const std::unique_ptr<MujocoSubject> s = settled.snapshot();
  PerturbationOutcome out;
  out.id = p.id;
  const Truth start = s->truth();
  if (!s->start_perturbation(p)) {
    throw std::logic_error("perturbation " + p.id + " refused by a standing snapshot");
  }
  const Nanos end = s->now() + from_seconds(p.duration_s + recovery_s);
  while (s->now() < end) {
    s->advance_to(s->now() + tick);
    s->apply_stimulation(stim);
    const Truth& t = s->truth();
    if (t.fallen) {
      out.fell = true;
      out.fall_reason = t.fall_reason;
      break;
    }
    const Vec3 dw{t.walker_force_n.x - start.walker_force_n.x,
                  t.walker_force_n.y - start.walker_force_n.y,
                  t.walker_force_n.z - start.walker_force_n.z};
    out.peak_arm_force_change_n =
        std::max(out.peak_arm_force_change_n, std::sqrt(dw.x * dw.x + dw.y * dw.y + dw.z * dw.z));
    const Vec2 dc{m_to_mm(t.com_m.x - start.com_m.x), m_to_mm(t.com_m.y - start.com_m.y)};
    if (std::hypot(dc.x, dc.y) > out.peak_com_shift_mm) {
      out.peak_com_shift_mm = std::hypot(dc.x, dc.y);
      out.com_shift_at_peak_mm = dc;
    }
    out.peak_cop_shift_mm = std::max(
        out.peak_cop_shift_mm,
        m_to_mm(std::hypot(t.cop_m.x - start.cop_m.x, t.cop_m.y - start.cop_m.y)));
  }
  return out;
}

}  // namespace

std::vector<PerturbationOutcome> run_perturbations(
    const MujocoSubject& settled, const std::vector<config::Perturbation>& perturbations,
    double recovery_s, const std::vector<safety::ChannelCommand>& held_stimulation,
    const PerturbationRunOptions& options) {
  if (settled.truth().phase != SubjectPhase::standing) {
    throw std::invalid_argument("run_perturbations: the snapshot is not standing (" +
                                std::string(to_string(settled.truth().phase)) + ")");
  }
  if (options.threads < 1 || !(options.control_period_s > 0.0) || !(recovery_s >= 0.0)) {
    throw std::invalid_argument(
        "run_perturbations: threads must be >= 1, the control period > 0 and recovery >= 0");
  }
  const Nanos tick = from_seconds(options.control_period_s);
  std::vector<PerturbationOutcome> results(perturbations.size());
  // Perturbation i goes to thread i % threads; each writes only its own slots.
  std::vector<std::exception_ptr> errors(options.threads);
  const auto work = [&](unsigned k) {
    try {
      for (std::size_t i = k; i < perturbations.size(); i += options.threads) {
        results[i] = run_one(settled, perturbations[i], recovery_s, held_stimulation, tick);
      }
    } catch (...) {
      errors[k] = std::current_exception();
    }
  };
  std::vector<std::thread> pool;
  for (unsigned k = 1; k < options.threads; ++k) pool.emplace_back(work, k);
  work(0);
  for (std::thread& t : pool) t.join();
  for (const std::exception_ptr& e : errors) {
    if (e) std::rethrow_exception(e);
  }
  return results;
}

}  // namespace stance::sim
