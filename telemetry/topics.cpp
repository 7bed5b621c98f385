#include "telemetry/topics.hpp"

namespace stance::telemetry {

using namespace eprosima::fastdds::dds;

namespace {

// Every topic is KEEP_LAST; what differs is reliability, durability and depth.
template <class Qos>
Qos with(Qos q, ReliabilityQosPolicyKind reliability, DurabilityQosPolicyKind durability, int depth) {
  q.reliability().kind = reliability;
  q.durability().kind = durability;
  q.history().kind = KEEP_LAST_HISTORY_QOS;
  q.history().depth = depth;
  return q;
}

// Reliable writers announce what they hold every 100 ms instead of Fast DDS's default 3 s:
// a monitor that joins late, or a sample lost on a loaded machine, is repaired within a
// tenth of a second instead of seconds (the writers carry a few samples a second).
DataWriterQos fast_repair(DataWriterQos q) {
  q.reliable_writer_qos().times.heartbeatPeriod = eprosima::fastrtps::Duration_t(0, 100'000'000);
  return q;
}

constexpr int kCommandDepth = 16;
constexpr int kTelemetryWriterDepth = 64;

}  // namespace

DataWriterQos telemetry_writer_qos() {
  return with(DATAWRITER_QOS_DEFAULT, BEST_EFFORT_RELIABILITY_QOS, VOLATILE_DURABILITY_QOS,
              kTelemetryWriterDepth);
}

DataReaderQos telemetry_reader_qos(int depth) {
  return with(DATAREADER_QOS_DEFAULT, BEST_EFFORT_RELIABILITY_QOS, VOLATILE_DURABILITY_QOS, depth);
}

DataWriterQos latched_writer_qos(int depth) {
  return fast_repair(
      with(DATAWRITER_QOS_DEFAULT, RELIABLE_RELIABILITY_QOS, TRANSIENT_LOCAL_DURABILITY_QOS, depth));
}

DataReaderQos latched_reader_qos(int depth) {
  return with(DATAREADER_QOS_DEFAULT, RELIABLE_RELIABILITY_QOS, TRANSIENT_LOCAL_DURABILITY_QOS, depth);
}

DataWriterQos command_writer_qos() {
  return fast_repair(
      with(DATAWRITER_QOS_DEFAULT, RELIABLE_RELIABILITY_QOS, VOLATILE_DURABILITY_QOS, kCommandDepth));
}

DataReaderQos command_reader_qos() {
  return with(DATAREADER_QOS_DEFAULT, RELIABLE_RELIABILITY_QOS, VOLATILE_DURABILITY_QOS, kCommandDepth);
}

}  // namespace stance::telemetry
