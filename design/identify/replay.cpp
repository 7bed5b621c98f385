#include "design/identify/replay.hpp"

#include "control/cop_measurement.hpp"
#include "core/units.hpp"
#include "sim/world.hpp"

namespace stance::design::identify {

Replay::Replay(const RecordedSession& session, const ReplayOptions& options)
    : session_(session), options_(options) {
  const std::size_t n = session_.fit_rows.size();
  out_.walker_x_n.resize(n);
  out_.walker_y_n.resize(n);
  out_.cop_x_mm.resize(n);
  out_.cop_y_mm.resize(n);
}

const SimulatedSignals& Replay::simulate(const config::Profile& candidate) {
  sim::SimOptions sim_options;
  sim_options.sensor_noise_scale = 0.0;
  sim_options.postural_noise_scale = options_.postural_noise_seed ? 1.0 : 0.0;
  sim_options.seed = options_.postural_noise_seed.value_or(1);
  sim::World world(candidate, sim_options);
  ++simulations_;

  const RecordedColumns& c = session_.columns;
  commands_.resize(candidate.muscles.size());
  for (std::size_t m = 0; m < candidate.muscles.size(); ++m) {
    commands_[m].channel = candidate.muscles[m].channel;
    commands_[m].amplitude_ma = candidate.muscles[m].amplitude_ma;
  }
  const Nanos rise_duration = from_seconds(candidate.control.sit_to_stand_s);
  std::size_t next_pull = 0;
  std::size_t next_fit = 0;
  const control::CopThresholds thresholds{};
  for (std::size_t i = 0; i < session_.end_row; ++i) {
    const Nanos t = session_.t[i];
    world.advance_to(t);
    // Sampled at the start of the tick, as the control loop reads its sensors.
    if (next_fit < session_.fit_rows.size() && session_.fit_rows[next_fit] == i) {
      const Vec3 walker = world.walker().total();
      const control::CopMeasurement cop =
          control::measure_cop(world.plates(), candidate.plates, thresholds);
      out_.walker_x_n[next_fit] = walker.x;
      out_.walker_y_n[next_fit] = walker.y;
      // An invalid CoP (a fallen subject off the plates) reads as the plates' origin: far
      // from any recorded value, which is what the fit should see.
      out_.cop_x_mm[next_fit] = cop.valid ? m_to_mm(cop.cop_m.x) : 0.0;
      out_.cop_y_mm[next_fit] = cop.valid ? m_to_mm(cop.cop_m.y) : 0.0;
      ++next_fit;
    }
    while (next_pull < session_.pulls.size() && session_.pulls[next_pull].onset_row == i) {
      world.start_pull(session_.pulls[next_pull].profile);
      ++next_pull;
    }
    for (std::size_t m = 0; m < commands_.size(); ++m) {
      commands_[m].pw_us = static_cast<int>(c.pw_us[m][i]);
    }
    world.apply_stimulation(commands_);
    if (i == session_.rise_row) world.begin_rise(t, rise_duration);
    world.set_posture_target_mm(Vec2{c.target_x_mm[i], c.target_y_mm[i]});
  }
  out_.fell = world.truth().fallen;
  return out_;
}

}  // namespace stance::design::identify
