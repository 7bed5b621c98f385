// stance-candecode: reads a `candump -L` log (a file, or - for stdin) and prints every frame
// decoded per docs/can_protocol.md, then a summary with the worst-case bus load of the log.
// Exit 0: every frame documented and well-formed (or at most --max-bad were not); 1: more bad
// frames than allowed (each is printed with the reason); 2: usage or input error.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <cmath>
#include <fstream>
#include <iostream>
#include <string>

#include "config/load.hpp"
#include "drivers/socketcan/bus_load.hpp"
#include "drivers/socketcan/candump_format.hpp"
#include "drivers/socketcan/protocol_decoder.hpp"

int main(int argc, char** argv) {
  using namespace stance;
  CLI::App cli{"stance-candecode: check a candump -L log against stance's CAN protocol"};
  std::string log_file;
  std::string subject = "S1";
  std::string limits_file;
  int channels = 0;
  std::uint64_t max_bad = 0;
  bool quiet = false;
  cli.add_option("log", log_file, "candump -L log file, or - for stdin")->required();
  cli.add_option("--subject", subject, "Profile whose stimulator channels the log uses")
      ->capture_default_str();
  cli.add_option("--limits", limits_file, "Site limits file of that profile");
  cli.add_option("--channels", channels, "Stimulator channel count (instead of --subject)")
      ->check(CLI::Range(1, 48));
  cli.add_option("--max-bad", max_bad, "Bad frames allowed before exiting 1 (fault-injection logs)")
      ->capture_default_str();
  cli.add_flag("--quiet", quiet, "Print only bad frames and the summary");
  double time_scale = 1.0;
  cli.add_option("--time-scale", time_scale,
                 "Bus seconds per wall second of the capture (the --can-time-scale of the "
                 "session that made it): the load is per bus second")
      ->check(CLI::Range(0.01, 1.0))
      ->capture_default_str();
  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return cli.exit(e) == 0 ? 0 : 2;
  }

  can::NetworkLayout layout;
  try {
    if (channels > 0) {
      layout.stim_channels = channels;
    } else {
      layout = can::layout_for(config::load_profile_by_name(subject, limits_file));
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "stance-candecode: %s\n", e.what());
    return 2;
  }

  std::ifstream file;
  std::istream* in = &std::cin;
  if (log_file != "-") {
    file.open(log_file);
    if (!file) {
      std::fprintf(stderr, "stance-candecode: cannot read '%s'\n", log_file.c_str());
      return 2;
    }
    in = &file;
  }

  can::DecodeSummary summary;
  std::string line;
  std::uint64_t line_no = 0, unparsed = 0;
  while (std::getline(*in, line)) {
    ++line_no;
    can::CandumpLine l = can::parse_candump_line(line);
    if (l.frame && time_scale != 1.0) {
      l.frame->timestamp = static_cast<Nanos>(std::llround(static_cast<double>(l.frame->timestamp) * time_scale));
    }
    if (!l.frame) {
      if (l.error.empty()) continue;  // blank or comment
      ++unparsed;
      std::printf("line %llu: BAD unreadable: %s\n", static_cast<unsigned long long>(line_no), l.error.c_str());
      continue;
    }
    const can::FrameReport r = can::describe_frame(*l.frame, layout);
    summary.add(*l.frame, r);
    if (!r.documented || !quiet) {
      std::printf("%s%.6f %s %-24s %s: %s\n", r.documented ? "" : "BAD ", to_seconds(l.frame->timestamp),
                  l.interface.c_str(), can::to_compact(*l.frame).c_str(), r.kind.c_str(), r.text.c_str());
    }
  }
  const std::uint64_t bad = summary.bad + unparsed;
  std::printf("\n%llu frames, %llu bad, %.3f s\n", static_cast<unsigned long long>(summary.frames),
              static_cast<unsigned long long>(bad), to_seconds(summary.last - summary.first));
  for (const auto& [kind, n] : summary.by_kind) {
    std::printf("  %-44s %llu\n", kind.c_str(), static_cast<unsigned long long>(n));
  }
  std::printf("worst-case load of this log: %.1f kbit/s = %.1f %% of 1 Mbit/s\n",
              summary.bits_per_s() / 1000.0, 100.0 * summary.bits_per_s() / can::kBitrate);
  if (bad > max_bad) {
    std::printf("FAIL: %llu bad frames (allowed %llu)\n", static_cast<unsigned long long>(bad),
                static_cast<unsigned long long>(max_bad));
    return 1;
  }
  std::printf("OK\n");
  return 0;
}
