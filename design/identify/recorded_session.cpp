#include "design/identify/recorded_session.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>


namespace stance::design::identify {

namespace {

bool standing_state(const std::string& s) {
  return s == "stand" || s == "lean-target" || s == "perturbed" || s == "recovery";
}

}  // namespace

RecordedSession analyse(RecordedColumns columns, const config::Profile& subject) {
  RecordedSession s;
  s.columns = std::move(columns);
  const RecordedColumns& c = s.columns;
  const std::size_t n = c.t_s.size();
  const std::string& file = c.file;
  if (n < 2) throw IdentifyError(file + ": the recording has fewer than 2 rows");

  s.t.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(c.t_s[i]) || (i > 0 && c.t_s[i] <= c.t_s[i - 1])) {
      throw IdentifyError(fmt::format("{}: row {}: t_s {} does not increase", file, i + 2, c.t_s[i]));
    }
    s.t[i] = static_cast<Nanos>(std::llround(c.t_s[i] * 1e9));
  }
  for (std::size_t m = 0; m < c.pw_us.size(); ++m) {
    for (std::size_t i = 0; i < n; ++i) {
      const double pw = c.pw_us[m][i];
      if (!(pw >= 0.0) || pw != std::floor(pw)) {
        throw IdentifyError(fmt::format("{}: row {}: pw_{} = {} is not a whole number of us >= 0",
                                        file, i + 2, subject.muscles[m].name, pw));
      }
    }
  }

  // The rise: the first row that leaves sit.
  std::size_t rise = n;
  for (std::size_t i = 0; i < n; ++i) {
    if (c.state[i] != "sit") {
      rise = i;
      break;
    }
  }
  if (rise == n || !standing_state(c.state[rise])) {
    throw IdentifyError(file + ": no sit-to-stand (the state never leaves sit for stand)");
  }
  s.rise_row = rise;
  // The replay stops where the subject sits down again or a fault takes over.
  s.end_row = n;
  for (std::size_t i = rise; i < n; ++i) {
    if (!standing_state(c.state[i])) {
      s.end_row = i;
      break;
    }
  }
  // The end of the rise ramp, then the settle time.
  std::size_t rise_end = s.end_row;
  for (std::size_t i = rise; i < s.end_row; ++i) {
    if (c.ramp[i] == 0.0) {
      rise_end = i;
      break;
    }
  }
  const Nanos fit_from =
      rise_end < s.end_row ? s.t[rise_end] + from_seconds(kSettleAfterRiseS) : s.t[n - 1] + 1;

  // The pulls: each run of rows with a pull direction.
  const Nanos rise_time = PullShape{}.rise;
  for (std::size_t i = 0; i < s.end_row; ++i) {
    if (c.pull_dir[i].empty()) continue;
    const std::optional<PullDirection> dir = parse_pull_direction(c.pull_dir[i]);
    if (!dir) {
      throw IdentifyError(fmt::format("{}: row {}: pull_dir '{}' is not FO, BA, RI or LE", file,
                                      i + 2, c.pull_dir[i]));
    }
    std::size_t j = i;
    double peak = 0.0;
    while (j < s.end_row && c.pull_dir[j] == c.pull_dir[i]) {
      if (std::isfinite(c.pull_n[j])) peak = std::max(peak, c.pull_n[j]);
      ++j;
    }
    if (peak > 0.0 && std::isfinite(c.pull_n[i])) {
      // Into the rise by pull_n / peak of its duration at the first sample.
      const double into = std::clamp(c.pull_n[i] / peak, 0.0, 1.0) * static_cast<double>(rise_time);
      const Nanos onset = s.t[i] - static_cast<Nanos>(std::llround(into));
      std::size_t row = i;
      while (row > 0 && std::llabs(s.t[row - 1] - onset) <= std::llabs(s.t[row] - onset)) --row;
      s.pulls.push_back({row, PullProfile{*dir, peak, PullShape{}}});
    }
    i = j - 1;
  }

  // Rows fitted: standing, no ramp, settled. Quiet: not within a pull's response.
  std::vector<bool> in_pull(n, false);
  bool fitted_pull = false;
  for (const RecordedPull& p : s.pulls) {
    const Nanos until = s.t[p.onset_row] + p.profile.shape.total() + from_seconds(kPullResponseS);
    for (std::size_t i = p.onset_row; i < n && s.t[i] < until; ++i) in_pull[i] = true;
    if (s.t[p.onset_row] >= fit_from) fitted_pull = true;
  }
  if (!fitted_pull) {
    throw IdentifyError(file + ": no pull while standing (pull_dir is empty after the rise)");
  }
  double longest_quiet = 0.0;
  std::size_t quiet_start = n;
  for (std::size_t i = 0; i < s.end_row; ++i) {
    const bool fit = standing_state(c.state[i]) && c.ramp[i] == 0.0 && s.t[i] >= fit_from &&
                     std::isfinite(c.walker_x_n[i]) && std::isfinite(c.walker_y_n[i]) &&
                     std::isfinite(c.cop_x_mm[i]) && std::isfinite(c.cop_y_mm[i]);
    if (fit) s.fit_rows.push_back(i);
    const bool quiet = fit && !in_pull[i];
    if (quiet && quiet_start == n) quiet_start = i;
    if (quiet_start != n) {
      longest_quiet = std::max(longest_quiet, to_seconds(s.t[i] - s.t[quiet_start]));
    }
    if (!quiet) quiet_start = n;
  }
  s.quiet_s = longest_quiet;
  if (longest_quiet < kMinQuietS) {
    throw IdentifyError(fmt::format(
        "{}: no quiet standing of {} s (standing, no ramp, no pull for {} s after a pull, {} s "
        "after the rise); the longest is {:.2f} s",
        file, kMinQuietS, kPullResponseS, kSettleAfterRiseS, longest_quiet));
  }
  return s;
}

}  // namespace stance::design::identify
