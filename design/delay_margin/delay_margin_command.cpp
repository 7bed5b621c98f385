#include "design/delay_margin/delay_margin_command.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <numbers>
#include <string>

#include "core/units.hpp"
#include "design/delay_margin/delay_margin.hpp"
#include "design/tune_checkpoint.hpp"

namespace stance::design {
namespace {

using delay_margin::DelayMargins;

constexpr double kSeedDelayS = 0.135;    // seed 002 §II.B: tau_M 85 ms + tau_F 40 + tau_E 10
constexpr double kSeedMarginDeg = 20.0;  // seed 002 §II.A's robustness rule
constexpr double kSeedCutoffHz = 10.0;   // seed 002 §III.A's Butterworth
constexpr double kMaxRateHz = 10000.0;

struct DelayMarginOptions {
  double kp = 750.0;
  double kd = 350.0;
  double mass = 76.0;
  double inertia = 66.0;
  double com_height = 0.87;
  bool butterworth = false;
  double rate_hz = 100.0;
  bool rate_given = false;
  std::string json;
};

// The first rule an input breaks, naming the option; empty if none.
std::string input_problem(const DelayMarginOptions& o) {
  const auto bad = [](double v) { return !std::isfinite(v); };
  if (bad(o.kp) || o.kp < 0.0) return fmt::format("--kp {}: the gain must be >= 0 N m/rad", o.kp);
  if (bad(o.kd) || o.kd < 0.0) return fmt::format("--kd {}: the gain must be >= 0 N m s/rad", o.kd);
  if (bad(o.mass) || !(o.mass > 0.0)) return fmt::format("--mass {}: must be > 0 kg", o.mass);
  if (bad(o.inertia) || !(o.inertia > 0.0)) {
    return fmt::format("--inertia {}: the inertia about the ankle must be > 0 kg m^2", o.inertia);
  }
  if (bad(o.com_height) || !(o.com_height > 0.0)) {
    return fmt::format("--com-height {}: the COM must be > 0 m above the ankle", o.com_height);
  }
  if (o.rate_given && !o.butterworth) {
    return "--rate-hz is the Butterworth filter's sample rate: it needs --butterworth";
  }
  if (bad(o.rate_hz) || !(o.rate_hz > 2.0 * kSeedCutoffHz)) {
    return fmt::format("--rate-hz {}: must be above twice the {} Hz cutoff", o.rate_hz,
                       kSeedCutoffHz);
  }
  // The filter's response is summed from its impulse response, whose length grows with the
  // rate; control rates are 100 to 1000 Hz.
  if (o.rate_hz > kMaxRateHz) {
    return fmt::format("--rate-hz {}: must be at most {} Hz", o.rate_hz, kMaxRateHz);
  }
  return {};
}

nlohmann::json optional_number(const std::optional<double>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

int run(const DelayMarginOptions& o) {
  const auto refuse = [](const std::string& why) {
    std::fprintf(stderr, "delay-margin refused; nothing was written: %s\n", why.c_str());
    return 2;
  };
  if (const std::string why = input_problem(o); !why.empty()) return refuse(why);
  const std::filesystem::path dir = std::filesystem::absolute(o.json).parent_path();
  if (!std::filesystem::is_directory(dir)) {
    return refuse(fmt::format("--json {}: directory {} does not exist", o.json, dir.string()));
  }
  delay_margin::PendulumParameters pendulum{o.mass, o.inertia, o.com_height, kGravity};
  delay_margin::PdGains gains{o.kp, o.kd};
  std::optional<delay_margin::ButterworthResponse> filter;
  if (o.butterworth) filter.emplace(kSeedCutoffHz, o.rate_hz);
  const delay_margin::PendulumLoop loop(pendulum, gains, filter);
  DelayMargins m;
  try {
    m = delay_margin::analyse_delay_margins(loop, kSeedMarginDeg);
  } catch (const delay_margin::LoopNotAnalysable& e) {
    return refuse(fmt::format("--kp {} --kd {}{} on m {} kg, I {} kg m^2, h {} m: {}", o.kp, o.kd,
                              o.butterworth ? " --butterworth" : "", o.mass, o.inertia,
                              o.com_height, e.what()));
  }
  const double at_seed_deg = m.phase_margin_deg(kSeedDelayS);
  const std::string filter_text =
      o.butterworth ? fmt::format("3rd-order {} Hz Butterworth of control/ at {} Hz", kSeedCutoffHz,
                                  o.rate_hz)
                    : "no feedback filter";
  std::printf(
      "seed 002 pendulum: m %g kg, I %g kg m^2 about the ankle, h %g m (m g h %.1f N m/rad)\n",
      o.mass, o.inertia, o.com_height, pendulum.gravity_stiffness_n_m_per_rad());
  std::printf("PD: KP %g N m/rad, KD %g N m s/rad; %s\n", o.kp, o.kd, filter_text.c_str());
  for (const auto& c : m.crossovers) {
    std::printf(
        "  gain crossover                       %.4f rad/s (%.3f Hz), phase margin %.2f deg at "
        "zero delay\n",
        c.frequency_rad_s, c.frequency_rad_s / (2.0 * std::numbers::pi),
        c.phase_margin_rad * 180.0 / std::numbers::pi);
  }
  std::printf(
      "  low-frequency gain margin            %.2f dB (the loop gain may fall this far before the "
      "pendulum tips; seed 002 §II.A asked for -1 dB)\n",
      m.gain_margin_db);
  std::printf("  largest stable delay (Nyquist)       %.4f s\n", m.largest_stable_delay_s);
  std::printf("  phase margin at %.0f ms               %.2f deg\n", 1e3 * kSeedDelayS, at_seed_deg);
  if (m.largest_delay_with_required_margin_s) {
    std::printf("  largest delay with >= %.0f deg margin  %.4f s\n", kSeedMarginDeg,
                *m.largest_delay_with_required_margin_s);
  } else {
    std::printf("  largest delay with >= %.0f deg margin  none: below %.0f deg at zero delay\n",
                kSeedMarginDeg, kSeedMarginDeg);
  }

  nlohmann::json j;
  j["tool"] = "stance-design delay-margin";
  nlohmann::json inputs;
  inputs["kp_n_m_per_rad"] = o.kp;
  inputs["kd_n_m_s_per_rad"] = o.kd;
  inputs["mass_kg"] = o.mass;
  inputs["inertia_kg_m2"] = o.inertia;
  inputs["com_height_m"] = o.com_height;
  inputs["gravity_m_s2"] = kGravity;
  inputs["butterworth"] = o.butterworth;
  inputs["butterworth_cutoff_hz"] =
      o.butterworth ? nlohmann::json(kSeedCutoffHz) : nlohmann::json(nullptr);
  inputs["butterworth_rate_hz"] =
      o.butterworth ? nlohmann::json(o.rate_hz) : nlohmann::json(nullptr);
  inputs["required_phase_margin_deg"] = kSeedMarginDeg;
  inputs["seed_delay_s"] = kSeedDelayS;
  j["inputs"] = inputs;
  nlohmann::json crossovers = nlohmann::json::array();
  for (const auto& c : m.crossovers) {
    nlohmann::json one;
    one["frequency_rad_s"] = c.frequency_rad_s;
    one["phase_margin_deg_at_zero_delay"] = c.phase_margin_rad * 180.0 / std::numbers::pi;
    crossovers.push_back(one);
  }
  j["gain_crossovers"] = crossovers;
  j["gain_margin_db"] = m.gain_margin_db;
  j["largest_stable_delay_s"] = m.largest_stable_delay_s;
  j["phase_margin_deg_at_135ms"] = at_seed_deg;
  j["largest_delay_with_20deg_margin_s"] = optional_number(m.largest_delay_with_required_margin_s);
  try {
    write_file_atomically(o.json, j.dump(2) + "\n");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "delay-margin: %s; nothing was written\n", e.what());
    return 1;
  }
  std::printf("wrote %s\n", o.json.c_str());
  return 0;
}

}  // namespace

void register_delay_margin_command(CLI::App& app, CommandContext& context) {
  auto o = std::make_shared<DelayMarginOptions>();
  CLI::App* cmd = app.add_subcommand(
      "delay-margin",
      "Delay margins of seed 002's PD-controlled inverted pendulum (its §II), from the linear "
      "loop: the largest stable total loop delay (Nyquist), the phase margin at the seed's "
      "135 ms and the largest delay keeping the seed's 20 deg phase margin; prints a table and "
      "writes JSON. Exit 2, writing nothing, on bad input or a loop unstable at zero delay");
  cmd->add_option("--kp", o->kp, "Proportional gain, N m/rad (seed 002 §III.A)")
      ->capture_default_str();
  cmd->add_option("--kd", o->kd, "Derivative gain, N m s/rad (seed 002 §III.A)")
      ->capture_default_str();
  cmd->add_option("--mass", o->mass, "Body mass, kg (seed 002 §II.A)")->capture_default_str();
  cmd->add_option("--inertia", o->inertia, "Body inertia about the ankle, kg m^2 (seed 002 §II.A)")
      ->capture_default_str();
  cmd->add_option("--com-height", o->com_height, "COM height above the ankle, m (seed 002 §II.A)")
      ->capture_default_str();
  cmd->add_flag("--butterworth", o->butterworth,
                "Filter the feedback with control/'s 3rd-order 10 Hz Butterworth (seed 002 "
                "§III.A), the digital filter at --rate-hz");
  cmd->add_option("--rate-hz", o->rate_hz,
                  "Control rate the Butterworth runs at (the profiles' rate_hz); only with "
                  "--butterworth. Its sample-and-hold lag is not included: count it in the delay")
      ->capture_default_str()
      ->each([o](const std::string&) { o->rate_given = true; });
  cmd->add_option("--json", o->json, "JSON file to write (atomically)")->required();
  cmd->callback([o, &context] { context.exit_code = run(*o); });
}

}  // namespace stance::design
