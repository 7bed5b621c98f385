#include "telemetry/telemetry_publisher.hpp"

#include <fastdds/dds/core/status/PublicationMatchedStatus.hpp>

#include <cstdio>
#include <stdexcept>

#include "telemetry/display_frames.hpp"
#include "telemetry/topics.hpp"

namespace stance::telemetry {

namespace {

using eprosima::fastrtps::types::ReturnCode_t;

// Sized for bursts: a warning that flaps every tick at 1 kHz is ~500 states and ~500 events a
// second, and the publisher thread may be descheduled for a while on a loaded machine.
constexpr std::size_t kStateRing = 1024;
constexpr std::size_t kEventRing = 1024;
constexpr std::int32_t kShutdownAckWaitS = 2;
constexpr std::size_t kDisplayRing = 16;
// The publisher thread wakes at least this often for JPEG frames and shutdown.
constexpr auto kIdleWake = std::chrono::milliseconds(20);
constexpr auto kProfileRepeat = std::chrono::seconds(1);

// Ring prototypes sized like the real values, so pushes copy into storage that is already
// large enough (no allocation on the control thread once the ring has gone round).
app::TickRecord tick_prototype(const config::Profile& p) {
  app::TickRecord r;
  r.applied_pw_us.assign(p.muscles.size(), 0);
  r.active_flags.reserve(512);
  return r;
}
states::Event event_prototype() {
  states::Event e;
  e.why.text.reserve(256);
  e.command.reserve(128);
  return e;
}
StateSnapshot state_prototype() {
  StateSnapshot s;
  s.why.text.reserve(256);
  return s;
}

template <class PubSubType>
dds::DataWriter* make_writer(Participant& p, const char* topic, const DataWriterQos& qos) {
  dds::DataWriter* w = p.create_writer<PubSubType>(topic, qos);
  if (!w) {
    throw std::runtime_error(std::string("cannot create the DDS writer of ") + topic +
                             (p.config().security.enabled()
                                  ? ": access control does not permit this identity to publish it"
                                  : ""));
  }
  return w;
}

}  // namespace

TelemetryPublisher::TelemetryPublisher(const TelemetryConfig& config,
                                       const config::Profile& profile)
    : config_(config),
      profile_(profile),
      telemetry_rate_hz_(profile.control.rate_hz / config.decimation),
      ticks_(config.queue_capacity, tick_prototype(profile)),
      states_(kStateRing, state_prototype()),
      events_(kEventRing, event_prototype()),
      display_(kDisplayRing, DisplayTick{}),
      display_period_(from_seconds(1.0 / config.display_rate_hz)),
      tick_(tick_prototype(profile)),
      state_(state_prototype()),
      event_(event_prototype()) {
  check_profile_fits(profile);
  participant_ = std::make_unique<Participant>(config.participant);
  Participant& p = *participant_;
  telemetry_writer_ = make_writer<msg::TelemetryPubSubType>(p, topic::kTelemetry,
                                                            telemetry_writer_qos());
  state_writer_ = make_writer<msg::SupervisorStatePubSubType>(p, topic::kState,
                                                              latched_writer_qos(kStateHistory));
  event_writer_ = make_writer<msg::EventPubSubType>(p, topic::kEvents,
                                                    latched_writer_qos(config.event_history));
  profile_writer_ = make_writer<msg::ProfilePubSubType>(p, topic::kProfile, latched_writer_qos(1));
  display_writer_ = make_writer<msg::DisplayStatePubSubType>(p, topic::kDisplay,
                                                             latched_writer_qos(1));
  if (config.jpeg_rate_hz > 0.0) {
    if (jpeg_frames_supported()) {
      frame_writer_ = make_writer<msg::DisplayFramePubSubType>(p, topic::kDisplayJpeg,
                                                               latched_writer_qos(1));
      frame_period_ = std::chrono::duration_cast<std::chrono::steady_clock::duration>(
          std::chrono::duration<double>(1.0 / config.jpeg_rate_hz));
    } else {
      std::fprintf(stderr, "telemetry: %s not published: this build has no display renderer\n",
                   topic::kDisplayJpeg);
    }
  }
  if (config.allow_remote_commands) {
    if (!config.participant.security.enabled()) {
      throw std::logic_error("remote commanding without DDS Security: validate() first");
    }
    commands_ = std::make_unique<RemoteCommandReader>(p);
  }

  profile_msg_ = to_msg(profile, telemetry_rate_hz_);
  write(profile_writer_, &profile_msg_);
  next_profile_ = std::chrono::steady_clock::now() + kProfileRepeat;
  fill_display_geometry(profile, display_msg_);
  thread_ = std::thread([this] { run(); });
}

TelemetryPublisher::~TelemetryPublisher() {
  shutdown();
  commands_.reset();  // its reader goes before the participant
  participant_.reset();
}

PublisherStats TelemetryPublisher::shutdown() {
  if (thread_.joinable()) {
    stop_.store(true);
    wake_.notify();
    thread_.join();
    // Reliable means delivered: give matched readers a moment to acknowledge the last
    // states and events (the final fault, the sit) before the participant goes.
    const eprosima::fastrtps::Duration_t grace(kShutdownAckWaitS, 0);
    for (dds::DataWriter* w : {state_writer_, event_writer_, profile_writer_, display_writer_}) {
      w->wait_for_acknowledgments(grace);
    }
  }
  return stats();
}

void TelemetryPublisher::offer(const app::TickRecord& record, const states::Decision& decision,
                               std::span<const states::Event> events) {
  if (stop_.load(std::memory_order_relaxed)) {
    dropped_.fetch_add(1, std::memory_order_relaxed);
    return;
  }
  bool pushed = false;
  if (ticks_seen_++ % static_cast<std::uint64_t>(config_.decimation) == 0) {
    offered_.fetch_add(1, std::memory_order_relaxed);
    if (ticks_.try_push(record)) {
      pushed = true;
    } else {
      dropped_.fetch_add(1, std::memory_order_relaxed);
    }
  }
  if (!last_state_ || !last_state_->same_as(decision)) {
    StateSnapshot s = StateSnapshot::of(decision, record.t);
    if (states_.try_push(s)) {
      pushed = true;
      last_state_ = std::move(s);
    } else {
      events_dropped_.fetch_add(1, std::memory_order_relaxed);  // retried next tick
    }
  }
  for (const states::Event& e : events) {
    if (events_.try_push(e)) {
      pushed = true;
    } else {
      events_dropped_.fetch_add(1, std::memory_order_relaxed);
    }
  }
  if (record.t >= next_display_t_) {
    if (display_.try_push(DisplayTick::of(record))) pushed = true;
    next_display_t_ = record.t + display_period_;
  }
  if (pushed) wake_.notify();
}

std::optional<states::Command> TelemetryPublisher::poll_command() {
  return commands_ ? commands_->poll() : std::nullopt;
}

PublisherStats TelemetryPublisher::stats() const {
  PublisherStats s;
  s.offered = offered_.load();
  s.dropped = dropped_.load();
  s.published = published_.load();
  s.write_failures = write_failures_.load();
  s.states_published = states_published_.load();
  s.events_published = events_published_.load();
  s.events_dropped = events_dropped_.load();
  s.display_published = display_published_.load();
  s.frames_published = frames_published_.load();
  s.frame_failures = frame_failures_.load();
  return s;
}

int TelemetryPublisher::telemetry_readers() const {
  dds::PublicationMatchedStatus status;
  telemetry_writer_->get_publication_matched_status(status);
  return status.current_count;
}

bool TelemetryPublisher::rings_empty() const {
  return ticks_.empty() && states_.empty() && events_.empty() && display_.empty();
}

void TelemetryPublisher::write(dds::DataWriter* writer, void* sample) {
  if (!writer->write(sample)) write_failures_.fetch_add(1, std::memory_order_relaxed);
}

void TelemetryPublisher::run() {
  next_frame_ = std::chrono::steady_clock::now();
  while (true) {
    const bool stopping = stop_.load();
    publish_pending();
    const auto now = std::chrono::steady_clock::now();
    if (frame_writer_) publish_frame_if_due(now);
    if (now >= next_profile_) {
      write(profile_writer_, &profile_msg_);
      next_profile_ = now + kProfileRepeat;
    }
    if (stopping) break;  // everything offered before stop() has been published
    wake_.wait_for(kIdleWake, [this] { return !rings_empty() || stop_.load(); });
  }
}

void TelemetryPublisher::publish_pending() {
  // State and events first: they are what a monitor must never miss.
  while (states_.try_pop(state_)) {
    to_msg(state_, profile_, state_msg_);
    state_msg_.seq(++state_seq_);
    write(state_writer_, &state_msg_);
    states_published_.fetch_add(1, std::memory_order_relaxed);
  }
  const auto publish_event = [this](const states::Event& e) {
    to_msg(e, event_msg_);
    event_msg_.seq(++event_seq_);
    write(event_writer_, &event_msg_);
    events_published_.fetch_add(1, std::memory_order_relaxed);
  };
  while (events_.try_pop(event_)) publish_event(event_);
  if (commands_) {
    for (const states::Event& e : commands_->take_rejections()) publish_event(e);
  }
  while (ticks_.try_pop(tick_)) {
    to_msg(tick_, profile_, telemetry_msg_);
    // The sequence counts samples written, so a reader's gaps are losses on the wire; queue
    // drops before the wire are in `dropped`.
    telemetry_msg_.seq(published_.load(std::memory_order_relaxed) + 1);
    telemetry_msg_.dropped(dropped_.load(std::memory_order_relaxed));
    write(telemetry_writer_, &telemetry_msg_);
    published_.fetch_add(1, std::memory_order_relaxed);
  }
  bool display_changed = false;
  while (display_.try_pop(display_tick_)) display_changed = true;
  if (display_changed) {
    fill_display_tick(display_tick_, display_msg_);
    have_display_ = true;
    write(display_writer_, &display_msg_);
    display_published_.fetch_add(1, std::memory_order_relaxed);
  }
}

void TelemetryPublisher::publish_frame_if_due(std::chrono::steady_clock::time_point now) {
  if (!have_display_ || now < next_frame_) return;
  next_frame_ = now + frame_period_;
  try {
    msg::DisplayFrame frame;
    frame.seq(++frame_seq_);
    frame.t_ns(display_msg_.t_ns());
    frame.width(static_cast<std::uint16_t>(config_.jpeg_size_px));
    frame.height(static_cast<std::uint16_t>(config_.jpeg_size_px));
    frame.encoding("jpeg");
    frame.data(render_jpeg(display_msg_, config_.jpeg_size_px, config_.jpeg_quality));
    write(frame_writer_, &frame);
    frames_published_.fetch_add(1, std::memory_order_relaxed);
  } catch (const std::exception& e) {
    if (frame_failures_.fetch_add(1) == 0) {
      std::fprintf(stderr, "telemetry: display frame not rendered: %s\n", e.what());
    }
  }
}

}  // namespace stance::telemetry
