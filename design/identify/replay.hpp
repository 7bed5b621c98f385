#pragma once
// The recording replayed on the simulated subject, open loop: the recorded applied PWs every
// tick, the rise where the recording leaves sit, the recorded posture targets and the
// reconstructed pulls, each at the tick the control loop gave them (app/sim_session.cpp's
// order: advance to the tick, sample the sensors, fire the pull, write the stimulation, move
// the target). Sensor noise is off; postural noise is off unless a seed is given (hardware
// gives no noise seed, so a seed can only be a different one from the recording's).
#include <cstdint>
#include <optional>
#include <vector>

#include "config/profile.hpp"
#include "design/identify/recorded_session.hpp"
#include "safety/safe_stim_command.hpp"

namespace stance::design::identify {

// The simulated outputs at the recording's fit rows (RecordedSession::fit_rows order).
struct SimulatedSignals {
  std::vector<double> walker_x_n, walker_y_n, cop_x_mm, cop_y_mm;
  bool fell = false;
};

struct ReplayOptions {
  std::optional<std::uint64_t> postural_noise_seed;  // none: postural noise off
};

class Replay {
 public:
  // Keeps references: `session` must outlive the Replay.
  Replay(const RecordedSession& session, const ReplayOptions& options);

  // One simulation of the whole recording (up to session.end_row) with `candidate` (the
  // subject with the parameters under test). Reuses its buffers: no allocation per row.
  const SimulatedSignals& simulate(const config::Profile& candidate);
  std::uint64_t simulations() const { return simulations_; }

 private:
  const RecordedSession& session_;
  ReplayOptions options_;
  SimulatedSignals out_;
  std::vector<safety::ChannelCommand> commands_;
  std::uint64_t simulations_ = 0;
};

}  // namespace stance::design::identify
