#pragma once
// The topics stance publishes and the QoS of each, in one place so that the publisher, the
// monitor, the display and the tests agree (a reader whose QoS is incompatible with the
// writer's silently receives nothing).
//
// | topic                   | type            | QoS                                               |
// |-------------------------|-----------------|---------------------------------------------------|
// | rt/stance/telemetry     | Telemetry       | best effort, volatile, keep last: per tick        |
// | rt/stance/state         | SupervisorState | reliable, transient-local, keep last 64           |
// | rt/stance/events        | Event           | reliable, transient-local, keep last N            |
// | rt/stance/profile       | Profile         | reliable, transient-local, keep last 1            |
// | rt/stance/display       | DisplayState    | reliable, transient-local, keep last 1            |
// | rt/stance/display_jpeg  | DisplayFrame    | reliable, transient-local, keep last 1, low rate  |
// | rt/stance/command       | Command         | reliable, VOLATILE: a controller started later    |
// |                         |                 | must never execute an old command                 |
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>

namespace stance::telemetry {

namespace topic {
inline constexpr const char* kTelemetry = "rt/stance/telemetry";
inline constexpr const char* kState = "rt/stance/state";
inline constexpr const char* kEvents = "rt/stance/events";
inline constexpr const char* kProfile = "rt/stance/profile";
inline constexpr const char* kDisplay = "rt/stance/display";
inline constexpr const char* kDisplayJpeg = "rt/stance/display_jpeg";
inline constexpr const char* kCommand = "rt/stance/command";
}  // namespace topic

using eprosima::fastdds::dds::DataReaderQos;
using eprosima::fastdds::dds::DataWriterQos;

// Per-tick telemetry: best effort (a late sample is worth nothing; the loop rate is what
// matters), keep last `depth` (at the reader: samples buffered until the listener takes them).
DataWriterQos telemetry_writer_qos();
DataReaderQos telemetry_reader_qos(int depth = 256);

// State, events, profile, display, JPEG frames: reliable and transient-local, keep last
// `depth`, so a reader that joins late gets the newest `depth` samples at once.
DataWriterQos latched_writer_qos(int depth);
DataReaderQos latched_reader_qos(int depth);

// Commands: reliable, volatile, keep last a few.
DataWriterQos command_writer_qos();
DataReaderQos command_reader_qos();

// The state writer keeps the last 64 states, not just the newest: a reliable writer drops
// from its history what is not yet acknowledged, so with depth 1 a burst of changes (a warning
// flapping at 1 kHz) would lose states on the way to a reader that is briefly behind. A late
// reader therefore receives up to 64 recent states; the newest is the current one.
constexpr int kStateHistory = 64;

// Readers of state and events keep this many: more than any writer's history, so none is
// replaced before the reader's listener has taken it.
constexpr int kEventReaderDepth = 10000;

}  // namespace stance::telemetry
