// The TelemetryPublisher and TelemetrySubscriber in one process (label dds, run under
// scripts/netns-run): what offer() accepts is published numbered 1, 2, 3, ...; what the ring
// could not take is counted as dropped and that count rides on the samples; the profile,
// state and events arrive on their latched topics.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <mutex>
#include <thread>

#include "config/load.hpp"
#include "telemetry/monitor_stats.hpp"
#include "telemetry/subscriber.hpp"
#include "telemetry/telemetry_publisher.hpp"

namespace {

using namespace stance;
using namespace stance::telemetry;
using namespace std::chrono_literals;

template <class Pred>
bool eventually(Pred pred, std::chrono::milliseconds timeout = 20s) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (!pred()) {
    if (std::chrono::steady_clock::now() >= deadline) return false;
    std::this_thread::sleep_for(10ms);
  }
  return true;
}

struct Received {
  std::mutex mutex;
  SequenceTracker telemetry;
  std::uint64_t max_dropped = 0;
  bool dropped_decreased = false;
  std::vector<std::string> states;
  std::vector<std::string> event_reasons;
  std::string subject;
};

SubscriberHandlers handlers(Received& r) {
  SubscriberHandlers h;
  h.telemetry = [&r](const msg::Telemetry& t) {
    std::lock_guard lock(r.mutex);
    r.telemetry.add(t.seq());
    if (t.dropped() < r.max_dropped) r.dropped_decreased = true;
    r.max_dropped = std::max(r.max_dropped, t.dropped());
  };
  h.state = [&r](const msg::SupervisorState& s) {
    std::lock_guard lock(r.mutex);
    r.states.push_back(s.state().to_string());
  };
  h.event = [&r](const msg::Event& e) {
    std::lock_guard lock(r.mutex);
    r.event_reasons.push_back(e.reason_name().to_string());
  };
  h.profile = [&r](const msg::Profile& p) {
    std::lock_guard lock(r.mutex);
    r.subject = p.subject().to_string();
  };
  return h;
}

TEST(TelemetryPublisherInProcess, AcceptedSamplesArriveNumberedAndDropsAreCounted) {
  const config::Profile profile = config::load_profile_by_name("S1");
  TelemetryConfig config;
  config.queue_capacity = 8;  // small, so a burst overflows it
  config.jpeg_rate_hz = 0.0;
  config.participant.name = "inprocess-publisher";
  TelemetryPublisher publisher(config, profile);

  Received r;
  ParticipantConfig sub_config;
  sub_config.name = "inprocess-subscriber";
  TelemetrySubscriber subscriber(sub_config, handlers(r));
  ASSERT_TRUE(eventually([&] { return publisher.telemetry_readers() == 1; }));

  app::TickRecord rec;
  rec.applied_pw_us.assign(profile.muscles.size(), 0);
  states::Decision decision;
  states::Event e;
  e.kind = states::Event::Kind::refused;
  e.why = {states::ReasonCode::refused_seated, "seated"};
  // Warm up, paced, until the subscriber receives telemetry: the writer sees the match before
  // the reader does, and best-effort samples sent before the reader's side matches are gone.
  std::uint64_t warmup = 0;
  const auto warm_until = std::chrono::steady_clock::now() + 30s;
  while (std::chrono::steady_clock::now() < warm_until) {
    {
      std::lock_guard lock(r.mutex);
      if (r.telemetry.received() > 0) break;
    }
    rec.t = from_ms(static_cast<std::int64_t>(warmup));
    rec.tick = warmup++;
    publisher.offer(rec, decision, {});
    std::this_thread::sleep_for(1ms);
  }
  constexpr int kTicks = 20000;
  for (int i = 0; i < kTicks; ++i) {
    rec.t = from_ms(static_cast<std::int64_t>(warmup) + i);
    rec.tick = warmup + static_cast<std::uint64_t>(i);
    if (i == kTicks / 2) decision.state = states::State::stand;  // one state change
    const bool with_event = i % 1000 == 0;
    publisher.offer(rec, decision, with_event ? std::span<const states::Event>(&e, 1)
                                              : std::span<const states::Event>());
  }
  const PublisherStats s = publisher.shutdown();
  EXPECT_EQ(s.offered, warmup + static_cast<std::uint64_t>(kTicks));
  EXPECT_EQ(s.published + s.dropped, s.offered);
  EXPECT_GT(s.published, 0u);
  EXPECT_EQ(s.write_failures, 0u);
  EXPECT_EQ(s.events_published, 20u);
  EXPECT_EQ(s.events_dropped, 0u);
  EXPECT_EQ(s.states_published, 2u);  // sit (first offer), then stand

  // Reliable topics arrive whole; best-effort telemetry may lose samples, its last one too.
  ASSERT_TRUE(eventually([&] {
    std::lock_guard lock(r.mutex);
    return r.event_reasons.size() == 20 && r.states.size() == 2 && !r.subject.empty() &&
           r.telemetry.received() > 0;
  })) << [&] {
    std::lock_guard lock(r.mutex);
    return "events " + std::to_string(r.event_reasons.size()) + " of 20, states " +
           std::to_string(r.states.size()) + " of 2, profile " + (r.subject.empty() ? "no" : "yes") +
           ", telemetry received " + std::to_string(r.telemetry.received());
  }();
  std::lock_guard lock(r.mutex);
  std::printf("offered %llu, dropped %llu, published %llu, received %llu, lost %llu\n",
              static_cast<unsigned long long>(s.offered),
              static_cast<unsigned long long>(s.dropped),
              static_cast<unsigned long long>(s.published),
              static_cast<unsigned long long>(r.telemetry.received()),
              static_cast<unsigned long long>(r.telemetry.lost()));
  EXPECT_EQ(r.subject, profile.subject.name);
  EXPECT_EQ(r.states, (std::vector<std::string>{"sit", "stand"}));
  EXPECT_EQ(r.event_reasons.front(), "refused_seated");
  EXPECT_GE(*r.telemetry.first(), 1u);  // numbered from 1
  EXPECT_LE(*r.telemetry.last(), s.published);
  EXPECT_LE(r.telemetry.received() + r.telemetry.lost(), s.published);
  EXPECT_FALSE(r.dropped_decreased);
  EXPECT_LE(r.max_dropped, s.dropped);
}

TEST(TelemetryPublisherInProcess, ProfileTooLargeForTheIdlIsRejectedBeforeJoining) {
  config::Profile profile = config::load_profile_by_name("S1");
  while (profile.muscles.size() <= kMaxChannels) profile.muscles.push_back(profile.muscles[0]);
  EXPECT_THROW(TelemetryPublisher(TelemetryConfig{}, profile), std::invalid_argument);
}

}  // namespace
