#pragma once
// stance's side of the telemetry (design.md "One control tick": telemetry.offer(snapshot),
// never blocks; drops are counted). The control loop calls offer() after each tick; offer()
// copies what it needs into bounded lock-free rings and returns. A publisher thread owned by
// this object turns them into DDS samples on the rt/stance/ topics (telemetry/topics.hpp).
//
// Per-tick telemetry goes through a ring of queue_capacity samples; when the publisher falls
// behind, offer() drops the sample, counts it, and the count rides on every later sample
// (Telemetry.dropped). State changes and events go through their own rings, so a burst of
// telemetry can never push out a fault.
#include <atomic>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <thread>

#include "app/tick_record.hpp"
#include "config/profile.hpp"
#include "states/types.hpp"
#include "telemetry/convert.hpp"
#include "telemetry/participant.hpp"
#include "telemetry/remote_commands.hpp"
#include "telemetry/spsc_ring.hpp"
#include "telemetry/telemetry_config.hpp"
#include "telemetry/wake_signal.hpp"

namespace stance::telemetry {

struct PublisherStats {
  std::uint64_t offered = 0;          // telemetry samples offered (after decimation)
  std::uint64_t dropped = 0;          // of those, dropped because the ring was full
  std::uint64_t published = 0;        // telemetry samples written
  std::uint64_t write_failures = 0;   // DDS writes that returned an error (any topic)
  std::uint64_t states_published = 0;
  std::uint64_t events_published = 0;
  std::uint64_t events_dropped = 0;   // state/event ring full: should never happen
  std::uint64_t display_published = 0;
  std::uint64_t frames_published = 0;  // JPEG frames
  std::uint64_t frame_failures = 0;    // renderer refused the display state
};

class TelemetryPublisher {
 public:
  // Joins the domain, creates the writers, publishes the profile and starts the publisher
  // thread. `config` must have passed validate(); `profile` must outlive the publisher.
  // Throws std::runtime_error when DDS refuses (names the topic or the participant) and
  // std::invalid_argument when the profile does not fit the IDL bounds.
  TelemetryPublisher(const TelemetryConfig& config, const config::Profile& profile);
  ~TelemetryPublisher();  // publishes what is still queued, then leaves the domain
  TelemetryPublisher(const TelemetryPublisher&) = delete;
  TelemetryPublisher& operator=(const TelemetryPublisher&) = delete;

  // Control loop, once per tick, after the tick: never blocks, does not allocate once the
  // rings have been filled once. `events` are the events of this tick.
  void offer(const app::TickRecord& record, const states::Decision& decision,
             std::span<const states::Event> events);

  // Control loop: the next remote command, when remote commanding is enabled. Never blocks.
  std::optional<states::Command> poll_command();
  bool remote_commands_enabled() const { return commands_ != nullptr; }

  PublisherStats stats() const;
  // Stops accepting samples, publishes everything still queued, stops the thread and returns
  // the final counters. offer() after shutdown() only counts drops. Idempotent.
  PublisherStats shutdown();
  // Readers currently matched on rt/stance/telemetry (for waiting on monitors in tests).
  int telemetry_readers() const;
  double telemetry_rate_hz() const { return telemetry_rate_hz_; }

 private:
  void run();
  bool rings_empty() const;
  void publish_pending();
  void publish_frame_if_due(std::chrono::steady_clock::time_point now);
  void write(dds::DataWriter* writer, void* sample);

  const TelemetryConfig config_;
  const config::Profile& profile_;
  const double telemetry_rate_hz_;
  std::unique_ptr<Participant> participant_;
  dds::DataWriter* telemetry_writer_ = nullptr;
  dds::DataWriter* state_writer_ = nullptr;
  dds::DataWriter* event_writer_ = nullptr;
  dds::DataWriter* profile_writer_ = nullptr;
  dds::DataWriter* display_writer_ = nullptr;
  dds::DataWriter* frame_writer_ = nullptr;  // null when JPEG frames are off or unsupported
  std::unique_ptr<RemoteCommandReader> commands_;

  // Loop side (producer).
  SpscRing<app::TickRecord> ticks_;
  SpscRing<StateSnapshot> states_;
  SpscRing<states::Event> events_;
  SpscRing<DisplayTick> display_;
  WakeSignal wake_;
  std::optional<StateSnapshot> last_state_;
  std::uint64_t ticks_seen_ = 0;
  Nanos next_display_t_ = 0;
  Nanos display_period_ = 0;

  // Publisher thread (consumer) state, reused between samples.
  app::TickRecord tick_;
  StateSnapshot state_;
  states::Event event_;
  DisplayTick display_tick_;
  msg::Telemetry telemetry_msg_;
  // The profile, written at start and again every kProfileRepeat: reliable transient-local
  // should bring it to every reader, but a monitor that misses it could label nothing, and
  // one sample a second costs nothing (KEEP_LAST 1: readers joining later still get one).
  msg::Profile profile_msg_;
  std::chrono::steady_clock::time_point next_profile_{};
  msg::SupervisorState state_msg_;
  msg::Event event_msg_;
  msg::DisplayState display_msg_;
  bool have_display_ = false;
  std::uint64_t state_seq_ = 0;
  std::uint64_t event_seq_ = 0;
  std::uint64_t frame_seq_ = 0;
  std::chrono::steady_clock::time_point next_frame_{};
  std::chrono::steady_clock::duration frame_period_{};

  std::atomic<std::uint64_t> offered_{0}, dropped_{0}, published_{0}, write_failures_{0},
      states_published_{0}, events_published_{0}, events_dropped_{0}, display_published_{0},
      frames_published_{0}, frame_failures_{0};
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace stance::telemetry
