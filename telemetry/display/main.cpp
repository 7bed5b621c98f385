// stance-display: the subject's CoP target display (seed 001 Fig. 2c). Subscribes
// rt/stance/display (or replays a recorded file) and draws each state in a window in front of
// the subject (--fullscreen) or, headless, as numbered PNG frames in a directory
// (--headless --out DIR). Read-only: it creates no DDS writer.
#include <CLI/CLI.hpp>

#include <atomic>
#include <csignal>
#include <exception>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "telemetry/display/dds_display_source.hpp"
#include "telemetry/display/display_loop.hpp"
#include "telemetry/display/replay_source.hpp"
#include "telemetry/display/window_sink.hpp"
#include "telemetry/telemetry_config.hpp"

namespace {

std::atomic<bool> g_stop{false};
extern "C" void request_stop(int) { g_stop.store(true); }

}  // namespace

int main(int argc, char** argv) {
  using namespace stance;
  using namespace stance::display;
  CLI::App cli{"stance-display: the subject's CoP target display (seed 001 Fig. 2c)"};

  std::string replay_file;
  std::string config_file;
  std::optional<int> domain;
  std::string transport;
  std::string interface;
  std::string security_dir;
  bool headless = false;
  std::string out_dir;
  bool fullscreen = false;
  std::size_t max_frames = 0;
  std::optional<double> wait_s;
  LoopOptions loop;
  bool quiet = false;
  cli.add_option("--replay", replay_file,
                 "Replay display states from a JSON Lines file (one state per frame) instead of "
                 "subscribing rt/stance/display")
      ->check(CLI::ExistingFile);
  cli.add_option("--telemetry-config", config_file,
                 "TOML file with a [telemetry] table (domain, transport, security)");
  cli.add_option("--domain", domain, "DDS domain id (default 0)")
      ->check(CLI::Range(0, telemetry::kMaxDomainId));
  cli.add_option("--transport", transport, "builtin | shm | udp | loopback")
      ->check(CLI::IsMember({"builtin", "shm", "udp", "loopback"}));
  cli.add_option("--interface", interface, "Network interface for --transport udp");
  cli.add_option("--security", security_dir,
                 "Identity directory (scripts/security/make-lab-pki) for DDS Security");
  cli.add_flag("--headless", headless, "No window: write PNG frames to --out DIR");
  cli.add_option("--out", out_dir, "Directory for the PNG frames (created if missing)");
  cli.add_flag("--fullscreen", fullscreen, "Full-screen window (the subject's screen)");
  cli.add_option("--max-frames", max_frames, "Stop after N frames (default: run on)")
      ->check(CLI::PositiveNumber);
  cli.add_option("--rate", loop.rate_hz, "Frames per second")
      ->check(CLI::Range(0.01, kMaxRateHz))
      ->capture_default_str();
  cli.add_option("--wait", wait_s,
                 "Give up (exit 3) if no display state arrives within S seconds (default: wait)")
      ->check(CLI::PositiveNumber);
  cli.add_option("--width", loop.image_px.width, "Frame width in pixels")
      ->check(CLI::Range(64, 8192))
      ->capture_default_str();
  cli.add_option("--height", loop.image_px.height, "Frame height in pixels")
      ->check(CLI::Range(64, 8192))
      ->capture_default_str();
  cli.add_flag("--quiet", quiet, "No summary line at the end");
  try {
    cli.parse(argc, argv);
    if (headless && out_dir.empty()) throw CLI::ValidationError("--headless needs --out DIR");
    if (!headless && !out_dir.empty()) throw CLI::ValidationError("--out needs --headless");
    if (headless && fullscreen) {
      throw CLI::ValidationError("--fullscreen is for the window; it cannot go with --headless");
    }
    const bool dds_option = !config_file.empty() || domain || !transport.empty() ||
                            !interface.empty() || !security_dir.empty();
    if (!replay_file.empty() && dds_option) {
      throw CLI::ValidationError("--replay reads a file: it takes no DDS option");
    }
  } catch (const CLI::ParseError& e) {
    return cli.exit(e);
  }
  if (max_frames > 0) loop.max_frames = max_frames;
  loop.first_state_timeout_s = wait_s;

  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);
  try {
    std::unique_ptr<DisplayStateSource> source;
    if (!replay_file.empty()) {
      source = std::make_unique<ReplaySource>(replay_file);
    } else {
      telemetry::TelemetryConfig config = config_file.empty()
                                              ? telemetry::TelemetryConfig{}
                                              : telemetry::load_telemetry_config(config_file);
      telemetry::ParticipantConfig& pc = config.participant;
      pc.name = "stance-display";
      if (domain) pc.domain_id = *domain;
      if (!transport.empty()) pc.transport = *telemetry::parse_transport(transport);
      if (!interface.empty()) pc.interface = interface;
      if (!security_dir.empty()) pc.security.directory = security_dir;
      telemetry::validate_participant(pc, config_file.empty() ? "(command line)" : config_file);
      source = std::make_unique<DdsDisplaySource>(pc);
    }
    std::unique_ptr<FrameSink> sink;
    if (headless) {
      sink = std::make_unique<PngSink>(out_dir);
    } else {
      sink = std::make_unique<WindowSink>("stance display", fullscreen, loop.image_px);
    }
    LoopResult result;
    try {
      result = run_display_loop(*source, *sink, loop, g_stop, std::cerr);
    } catch (const NoDisplayStateError& e) {
      std::cerr << "stance-display: " << e.what() << '\n';
      return 3;
    }
    if (!quiet) {
      std::cout << "stance-display: " << result.frames_shown << " frames from "
                << source->describe();
      if (headless) std::cout << " written to " << out_dir;
      if (result.states_rejected > 0) {
        std::cout << ", " << result.states_rejected << " invalid states ignored";
      }
      std::cout << '\n';
    }
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "stance-display: " << e.what() << '\n';
    return 2;
  }
}
