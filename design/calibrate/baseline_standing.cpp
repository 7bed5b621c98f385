#include "design/calibrate/baseline_standing.hpp"

#include <cmath>
#include <optional>

#include <fmt/format.h>

#include "app/sim_session.hpp"
#include "core/geometry.hpp"
#include "sim/world.hpp"
#include "states/types.hpp"

namespace stance::design {
namespace {

states::Command command_of(states::Command::Kind kind, std::string posture = {}) {
  states::Command c;
  c.kind = kind;
  c.posture = std::move(posture);
  return c;
}

// Steps until the supervisor is in `state` with no ramp running, or `timeout` passes.
bool run_until_settled_in(app::SimSession& s, states::State state, Nanos timeout) {
  const Nanos end = s.next_time() + timeout;
  while (s.next_time() < end) {
    const app::TickRecord& r = s.step(std::nullopt);
    if (r.state == state && !r.ramp) return true;
    if (r.state == states::State::fault || s.subject_fell()) return false;
  }
  return false;
}

PostureStanding check_one(const config::Profile& profile, const config::Posture& posture,
                          std::uint64_t seed, const BaselineStandingOptions& o) {
  PostureStanding out;
  out.posture = posture.name;
  out.seed = seed;
  sim::SimOptions sim_options;
  sim_options.seed = seed;
  sim_options.model = o.model;
  app::LoopOptions loop_options;
  loop_options.stimulation = app::StimulationMode::baseline;
  app::SimSession session(profile, sim_options, loop_options);

  const Nanos timeout = from_seconds(o.timeout_s);
  session.step(command_of(states::Command::Kind::stand));
  bool reached = run_until_settled_in(session, states::State::stand, timeout);
  if (reached && posture.leaning()) {
    session.step(command_of(states::Command::Kind::lean, posture.name));
    reached = run_until_settled_in(session, states::State::lean_target, timeout);
  }
  out.reached = reached;

  const Nanos quiet_end = session.next_time() + from_seconds(o.quiet_s);
  const Nanos judge_from = quiet_end - from_seconds(o.judge_s);
  Vec2 cop_sum{};
  double walker_sum = 0.0;
  std::size_t n = 0;
  while (reached && session.next_time() < quiet_end) {
    const Nanos t = session.next_time();
    const app::TickRecord& r = session.step(std::nullopt);
    if (r.state == states::State::fault) out.faulted = true;
    if (session.subject_fell() || out.faulted) break;
    if (t >= judge_from && r.cop_valid) {
      cop_sum.x += r.cop_mm.x;
      cop_sum.y += r.cop_mm.y;
      walker_sum += std::hypot(r.walker_n.x, r.walker_n.y, r.walker_n.z);
      ++n;
    }
  }
  out.fell = session.subject_fell();
  out.faulted = out.faulted || session.loop().decision().state == states::State::fault;
  if (n > 0) {
    const Vec2 mean{cop_sum.x / n, cop_sum.y / n};
    out.cop_error_mm = std::hypot(mean.x - posture.target_x_mm, mean.y - posture.target_y_mm);
    out.walker_fraction_bw = walker_sum / n / profile.subject.weight_n();
  }
  if (out.fell) {
    out.why = "fell";
  } else if (out.faulted) {
    out.why = "the supervisor faulted";
  } else if (!out.reached) {
    out.why = "the posture was not reached within " + fmt::format("{:g}", o.timeout_s) + " s";
  } else if (n == 0) {
    out.why = "no valid CoP in the judged window";
  } else if (out.cop_error_mm > posture.tolerance_mm) {
    out.why = fmt::format("CoP {:.1f} mm from the target (tolerance {:g} mm)", out.cop_error_mm,
                          posture.tolerance_mm);
  } else if (out.walker_fraction_bw > o.max_walker_fraction_bw) {
    out.why = fmt::format("walker carries {:.1f} % BW (at most {:g} %)",
                          100.0 * out.walker_fraction_bw, 100.0 * o.max_walker_fraction_bw);
  }
  out.passed = out.why.empty();
  return out;
}

}  // namespace

std::vector<PostureStanding> check_baseline_standing(const config::Profile& profile,
                                                     const std::vector<std::string>& postures,
                                                     const BaselineStandingOptions& options) {
  std::vector<const config::Posture*> chosen;
  if (postures.empty()) {
    for (const config::Posture& p : profile.postures) chosen.push_back(&p);
  } else {
    for (const std::string& name : postures) {
      const config::Posture* p = profile.find_posture(name);
      if (p == nullptr) {
        throw std::invalid_argument("posture '" + name + "' is not in profile " +
                                    profile.subject.name);
      }
      chosen.push_back(p);
    }
  }
  std::vector<PostureStanding> out;
  for (const config::Posture* p : chosen) {
    for (std::uint64_t seed : options.seeds) out.push_back(check_one(profile, *p, seed, options));
  }
  return out;
}

bool all_passed(const std::vector<PostureStanding>& results) {
  for (const PostureStanding& r : results) {
    if (!r.passed) return false;
  }
  return !results.empty();
}

}  // namespace stance::design
