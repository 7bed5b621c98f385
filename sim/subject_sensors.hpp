#pragma once
// What both simulated subjects' sensors share (rung 1 sim/world_sensors.cpp, rung 2
// sim/mujoco/mujoco_sensors.cpp): the sample clock (a stamp and a sequence number per new
// sample), the seeded noise on plates and walker handles (sizes in subject_noise.hpp), the
// stimulator's status, and the checks on what the stimulator and the transfers are given.
// One implementation, so the rungs differ in their mechanics only.
#include <cstdint>
#include <string_view>
#include <vector>

#include "core/sensors.hpp"
#include "core/stimulation.hpp"
#include "core/time.hpp"
#include "safety/safe_stim_command.hpp"
#include "config/profile.hpp"
#include "sim/joint_sensor_delay.hpp"
#include "sim/muscle.hpp"
#include "sim/noise.hpp"

namespace stance::sim {

// A sensor's sample clock: a new sample (stamp now, sequence + 1) when asked at a new time,
// the same one again when asked twice at the same time.
struct SampleClock {
  bool taken = false;
  Nanos stamp = 0;
  std::uint32_t sequence = 0;
  // True when a new sample is due (and counts it).
  bool next(Nanos now) {
    if (taken && stamp == now) return false;
    taken = true;
    stamp = now;
    ++sequence;
    return true;
  }
};

// A plate wrench plus the plates' noise at scale k (six normals from rng, fx first).
Wrench noisy_plate_wrench(const Wrench& w, double k, Rng& rng);
// The walker's resultant shared equally between the handles, each with the load cells' noise
// at scale k (left then right, x y z).
void noisy_walker_sample(Vec3 total, double k, Rng& rng, WalkerSample& out);
// The 9 sensed joints' reading: `state` plus white noise of the profile's [joint_sensors]
// sizes at scale k (angle then rate, joint by joint), stamped `now` with `sequence`.
void noisy_joint_sample(const JointState& state, const config::JointSensorModel& sensors, double k,
                        Rng& rng, Nanos now, std::uint32_t sequence, JointSample& out);
// Each muscle's applied PW and amplitude, in profile order, into `status` (reusing its
// channel storage), stamped now.
void fill_stimulator_status(const MuscleBank& muscles, Nanos now, StimulatorStatus& status);
// Throws std::invalid_argument (before anything changes) for a channel the bank does not
// have or a negative / non-finite PW or amplitude.
void check_stimulation(const MuscleBank& muscles,
                       const std::vector<safety::ChannelCommand>& channels);
// Throws std::invalid_argument "<what>: duration must be > 0 ns, got N" for duration <= 0.
void check_transfer_duration(std::string_view what, Nanos duration);

}  // namespace stance::sim
