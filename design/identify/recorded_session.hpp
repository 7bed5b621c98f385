#pragma once
// What `stance-design identify` needs of a `--record` CSV: the inputs the simulated subject
// replays open loop (applied PWs, the rise, the posture targets, the pulls) and the outputs
// it is fitted to (walker forces, CoP), with the rows the fit uses: the pulls and the quiet
// standing between them. Reconstructing the pulls: the recorder writes the actuator's status
// as read at the start of each tick (app/control_loop.cpp), so a pull fired at tick k first
// shows at tick k+1 with the trapezoid's force 10 ms into its rise (core/pull.hpp); the onset
// is recovered from that first sample and the peak from the largest sample.
#include <stdexcept>
#include <string>
#include <vector>

#include "config/profile.hpp"
#include "core/pull.hpp"
#include "core/time.hpp"

namespace stance::app {
class Recording;
}

namespace stance::design::identify {

// A recording that cannot be fitted: names what is missing (exit code 2 at the command).
class IdentifyError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct RecordedPull {
  std::size_t onset_row = 0;  // the tick that fired it (the world starts it at that tick)
  PullProfile profile;
};

// The recording's columns, as read (one entry per row).
struct RecordedColumns {
  std::string file;  // for messages
  std::vector<double> t_s;
  std::vector<std::string> state;
  std::vector<double> ramp;
  std::vector<double> target_x_mm, target_y_mm;
  std::vector<double> walker_x_n, walker_y_n;
  std::vector<double> cop_x_mm, cop_y_mm;
  std::vector<double> pull_n;
  std::vector<std::string> pull_dir;
  std::vector<std::vector<double>> pw_us;  // per profile muscle, in profile order
};

struct RecordedSession {
  RecordedColumns columns;
  std::vector<Nanos> t;              // row times
  std::size_t rise_row = 0;          // first row whose state is not "sit": begin_rise there
  std::size_t end_row = 0;           // one past the last row replayed (before any sit-down)
  std::vector<RecordedPull> pulls;
  std::vector<std::size_t> fit_rows;  // rows the residuals cover
  double quiet_s = 0.0;              // longest quiet standing stretch used, s
};

// The rules, named in refusals.
inline constexpr double kSettleAfterRiseS = 1.0;   // the rise's last transients are not fitted
inline constexpr double kMinQuietS = 2.0;          // quiet standing a fit needs
inline constexpr double kPullResponseS = 3.0;      // what follows a pull belongs to it

// Reads the columns from a loaded recording. Throws IdentifyError "<file>: no <col> column".
RecordedColumns read_columns(const app::Recording& recording, const config::Profile& subject);

// Derives the replay and the fit window. Throws IdentifyError naming what is missing: no
// rise, no pull, no quiet standing of kMinQuietS, a PW that is not a whole non-negative
// number, a pull direction that is not FO/BA/RI/LE.
RecordedSession analyse(RecordedColumns columns, const config::Profile& subject);

}  // namespace stance::design::identify
