// stance-devsim: every device of stance's CAN bus, simulated and backed by the simulated
// subject, on a real SocketCAN interface, paced in real time: run it on vcan0 and then
// `stance run --drivers can --can-if vcan0` talks to it exactly as to the hardware.
// `--model two-plane|3d` selects the simulated subject (issue 13 "Selection"), as on `stance
// run`; the devices, the bus and the controller cannot tell which rung runs.
// Exit 0 after --duration, SIGINT/SIGTERM, or --exit-when-idle seconds without SYNC once
// SYNCs came; 2 on a setup error or a usage error (message on stderr).
#include <CLI/CLI.hpp>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <fstream>

#include "app/model_option.hpp"
#include "config/load.hpp"
#include "drivers/socketcan/socketcan_bus.hpp"
#include "sim/can_devices/device_simulators.hpp"
#include "sim/can_devices/fault_schedule.hpp"
#include "sim/make_subject.hpp"

namespace {
std::atomic<bool> g_stop{false};
void on_signal(int) { g_stop = true; }
}  // namespace

int main(int argc, char** argv) {
  using namespace stance;
  CLI::App cli{"stance-devsim: simulated CAN devices (stimulator, 4 CiA 402 actuators, sensor "
               "node, e-stop) backed by the simulated subject"};
  std::string iface = "vcan0", subject = "S1", limits_file, summary_file;
  std::uint64_t seed = 1;
  double duration_s = 0.0, idle_s = 0.0;
  bool no_walker = false, quiet = false;
  std::vector<std::string> fault_specs;
  cli.add_option("--can-if", iface, "SocketCAN interface")->capture_default_str();
  cli.add_option("--subject", subject, "Profile name or path")->capture_default_str();
  cli.add_option("--limits", limits_file, "Site limits file");
  cli.add_option("--seed", seed, "Seed of the simulated subject")->capture_default_str();
  cli.add_option("--duration", duration_s, "Stop after this many seconds (0: run until signalled)")
      ->check(CLI::NonNegativeNumber);
  cli.add_option("--exit-when-idle", idle_s, "Stop this many seconds after the last SYNC")
      ->check(CLI::NonNegativeNumber);
  cli.add_flag("--no-walker", no_walker, "The subject has no walker to hold");
  std::optional<sim::SubjectModel> model;
  app::add_model_option(cli, model);
  double physics_rate_hz = 1000.0;
  cli.add_option("--physics-rate", physics_rate_hz,
                 "Integration rate of the simulated subject, Hz (lower it on a slow CPU)")
      ->check(CLI::Range(200.0, 100000.0))
      ->capture_default_str();
  double time_scale = 1.0;
  cli.add_option("--time-scale", time_scale,
                 "Virtual interfaces only: the bus clock (and the subject) runs at this fraction "
                 "of the wall clock, for an emulated rig too slow for real time (stance run "
                 "--can-time-scale must match)")
      ->check(CLI::Range(0.01, 1.0))
      ->capture_default_str();
  cli.add_option("--fault", fault_specs, "KIND@SECONDS[:ARG[:ARG]] (repeatable; see fault_schedule.hpp)");
  cli.add_option("--summary-json", summary_file, "Write the subject's outcome (fell or not) here");
  cli.add_flag("--quiet", quiet, "No per-5-second status lines");
  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return cli.exit(e) == 0 ? 0 : 2;
  }

  try {
    const config::Profile profile = config::load_profile_by_name(subject, limits_file);
    const can::NetworkLayout layout = can::layout_for(profile);
    std::vector<sim::can_devices::TimedFault> faults;
    for (const std::string& s : fault_specs) faults.push_back(sim::can_devices::parse_fault(s));
    sim::can_devices::FaultSchedule schedule(std::move(faults));
    // The subject before the bus: a profile the chosen rung cannot build is refused (exit 2,
    // naming the key) without touching the interface.
    sim::SimOptions sim_options;
    sim_options.seed = seed;
    sim_options.walker = !no_walker;
    sim_options.physics_rate_hz = physics_rate_hz;
    sim_options.model = model.value_or(sim::SubjectModel::two_plane);
    const std::unique_ptr<sim::Subject> subject_sim = sim::make_subject(profile, sim_options);
    sim::Subject& world = *subject_sim;

    can::SocketCanOptions bus_options;
    bus_options.clock_origin = can::monotonic_now();
    bus_options.time_scale = time_scale;
    std::string error;
    std::unique_ptr<can::SocketCanBus> bus = can::SocketCanBus::open(iface, bus_options, error);
    if (!bus) {
      std::fprintf(stderr, "stance-devsim: %s\n", error.c_str());
      return 2;
    }
    sim::can_devices::DeviceSimulators devices(*bus, world, layout);
    devices.endpoint().errors().set_sink([](const std::string& m) { std::fprintf(stderr, "devsim: rejected %s\n", m.c_str()); });
    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);
    devices.power_on();
    std::fprintf(stderr, "stance-devsim: %s (model %s) on %s, seed %llu, %d stimulator channels\n",
                 profile.subject.name.c_str(), std::string(sim::to_string(sim_options.model)).c_str(),
                 iface.c_str(), static_cast<unsigned long long>(seed), layout.stim_channels);

    std::uint64_t syncs_seen = 0;
    Nanos last_sync = 0, next_status = from_seconds(5.0);
    while (!g_stop) {
      bus->wait_readable(from_ms(1));
      devices.poll();
      const Nanos now = bus->now();
      for (const std::string& f : schedule.apply_due(now, devices, *bus)) {
        std::fprintf(stderr, "stance-devsim: t=%.3f s fault %s\n", to_seconds(now), f.c_str());
      }
      if (devices.syncs() != syncs_seen) {
        syncs_seen = devices.syncs();
        last_sync = now;
      }
      if (duration_s > 0.0 && now >= from_seconds(duration_s)) break;
      if (idle_s > 0.0 && syncs_seen > 0 && now - last_sync >= from_seconds(idle_s)) break;
      if (!quiet && now >= next_status) {
        std::fprintf(stderr, "stance-devsim: t=%.0f s %s, %llu SYNC, stimulator %s\n", to_seconds(now),
                     std::string(sim::to_string(world.truth().phase)).c_str(),
                     static_cast<unsigned long long>(syncs_seen),
                     std::string(can::stim::to_string(devices.stimulator().keepalive().mode())).c_str());
        next_status += from_seconds(5.0);
      }
    }
    const sim::Truth& t = world.truth();
    std::fprintf(stderr, "stance-devsim: done at t=%.3f s: %llu SYNC, %s, %llu frames rejected\n",
                 to_seconds(bus->now()), static_cast<unsigned long long>(syncs_seen),
                 t.fallen ? ("subject FELL: " + t.fall_reason).c_str() : "subject did not fall",
                 static_cast<unsigned long long>(devices.endpoint().errors().total()));
    if (!summary_file.empty()) {
      std::ofstream out(summary_file);
      out << "{\"stayed_upright\": " << (t.fallen ? "false" : "true") << ", \"fell_at_s\": "
          << (t.fallen ? std::to_string(to_seconds(t.fell_at)) : "null") << ", \"syncs\": " << syncs_seen
          << ", \"rejected_frames\": " << devices.endpoint().errors().total()
          << ", \"pulls\": " << [&] {
               std::uint64_t n = 0;
               for (int i = 0; i < 4; ++i) n += devices.drive(static_cast<PullDirection>(i)).pulls_started();
               return n;
             }()
          << ", \"keepalive\": \"" << can::stim::to_string(devices.stimulator().keepalive().mode()) << "\"}\n";
      if (!out) {
        std::fprintf(stderr, "stance-devsim: cannot write '%s'\n", summary_file.c_str());
        return 2;
      }
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "stance-devsim: %s\n", e.what());
    return 2;
  }
  return 0;
}
