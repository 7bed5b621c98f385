#include "telemetry/participant.hpp"

#include <arpa/inet.h>
#include <ifaddrs.h>
#include <netinet/in.h>

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>

#include <memory>
#include <stdexcept>

#include "telemetry/security.hpp"

// AddressSanitizer builds: Debian's Fast DDS 2.9 deletes its statistics readers through a
// base of another size (StatisticsReaderImpl, in delete_participant), which ASan reports as
// new-delete-type-mismatch and aborts on, in every process that leaves a domain. The bug is
// in the library, not here, so the check is off in processes that link the DDS participant;
// everything else (leaks, overflows, use-after-free) stays on, and ASAN_OPTIONS still wins.
#if defined(__SANITIZE_ADDRESS__)
extern "C" const char* __asan_default_options() { return "new_delete_type_mismatch=0"; }
#endif

namespace stance::telemetry {

namespace {

using eprosima::fastdds::rtps::SharedMemTransportDescriptor;
using eprosima::fastdds::rtps::UDPv4TransportDescriptor;
using eprosima::fastrtps::rtps::IPLocator;
using eprosima::fastrtps::rtps::Locator_t;

// Initial peers are probed on the well-known ports of this many participant ids per host:
// the controller, several monitors, a display and a commander on one machine.
constexpr std::uint32_t kInitialPeersRange = 32;

// The IPv4 address of `interface` (a name such as "eth0", or an IPv4 literal).
std::string ipv4_of(const std::string& interface) {
  in_addr literal{};
  if (inet_pton(AF_INET, interface.c_str(), &literal) == 1) return interface;
  ifaddrs* list = nullptr;
  if (getifaddrs(&list) != 0) throw std::runtime_error("cannot list network interfaces");
  std::string found;
  for (ifaddrs* a = list; a != nullptr; a = a->ifa_next) {
    if (a->ifa_addr && a->ifa_addr->sa_family == AF_INET && interface == a->ifa_name) {
      char text[INET_ADDRSTRLEN] = {};
      const auto* in = reinterpret_cast<const sockaddr_in*>(a->ifa_addr);
      inet_ntop(AF_INET, &in->sin_addr, text, sizeof text);
      found = text;
      break;
    }
  }
  freeifaddrs(list);
  if (found.empty()) {
    throw std::runtime_error("telemetry interface '" + interface +
                             "' has no IPv4 address (is it up? names as `ip addr` shows them)");
  }
  return found;
}

}  // namespace

dds::DomainParticipantQos participant_qos(const ParticipantConfig& config) {
  dds::DomainParticipantQos q = dds::PARTICIPANT_QOS_DEFAULT;
  q.name(config.name);
  // A participant repeats its announcement every second instead of Fast DDS's 3 s, and makes
  // its first ten 100 ms apart: a monitor that joins while stance runs finds it within about
  // a second even when a first announcement is lost on a loaded machine.
  auto& discovery = q.wire_protocol().builtin.discovery_config;
  discovery.leaseDuration_announcementperiod = eprosima::fastrtps::Duration_t(1, 0);
  discovery.leaseDuration = eprosima::fastrtps::Duration_t(10, 0);
  discovery.initial_announcements.count = 10;
  discovery.initial_announcements.period = eprosima::fastrtps::Duration_t(0, 100'000'000);
  auto& transport = q.transport();
  switch (config.transport) {
    case Transport::builtin:
      break;
    case Transport::shm:
      transport.use_builtin_transports = false;
      transport.user_transports.push_back(std::make_shared<SharedMemTransportDescriptor>());
      break;
    case Transport::udp:
    case Transport::loopback: {
      const std::string ip =
          config.transport == Transport::loopback ? "127.0.0.1" : ipv4_of(config.interface);
      auto udp = std::make_shared<UDPv4TransportDescriptor>();
      udp->interfaceWhiteList.push_back(ip);
      udp->maxInitialPeersRange = kInitialPeersRange;
      transport.use_builtin_transports = false;
      transport.user_transports.push_back(udp);
      if (config.transport == Transport::loopback) {
        // No multicast on loopback: find the other participants by unicast probing.
        Locator_t peer;
        IPLocator::setIPv4(peer, 127, 0, 0, 1);
        q.wire_protocol().builtin.initialPeersList.push_back(peer);
      }
      break;
    }
  }
  if (config.security.enabled()) {
    for (auto& [name, value] : security_properties(security_files(config.security.directory))) {
      q.properties().properties().emplace_back(name, value);
    }
  }
  return q;
}

Participant::Participant(const ParticipantConfig& config) : config_(config) {
  const dds::DomainParticipantQos qos = participant_qos(config);
  participant_ =
      dds::DomainParticipantFactory::get_instance()->create_participant(config.domain_id, qos);
  if (!participant_) {
    throw std::runtime_error(
        "DDS participant on domain " + std::to_string(config.domain_id) + " (transport " +
        to_string(config.transport) + ") could not be created" +
        (config.security.enabled()
             ? ": DDS Security rejected the identity in " + config.security.directory.string() +
                   " (certificate, key, governance or permissions invalid or not signed by "
                   "the CA?)"
             : ""));
  }
  publisher_ = participant_->create_publisher(dds::PUBLISHER_QOS_DEFAULT);
  subscriber_ = participant_->create_subscriber(dds::SUBSCRIBER_QOS_DEFAULT);
  if (!publisher_ || !subscriber_) {
    participant_->delete_contained_entities();
    dds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
    throw std::runtime_error("DDS publisher/subscriber could not be created");
  }
}

Participant::~Participant() {
  participant_->delete_contained_entities();
  dds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
}

dds::Topic* Participant::topic(const char* name, dds::TypeSupport type) {
  if (auto it = topics_.find(name); it != topics_.end()) return it->second;
  if (participant_->find_type(type.get_type_name()).empty()) {
    if (type.register_type(participant_) != ReturnCode_t::RETCODE_OK) return nullptr;
  }
  dds::Topic* t = participant_->create_topic(name, type.get_type_name(), dds::TOPIC_QOS_DEFAULT);
  if (t) topics_.emplace(name, t);
  return t;
}

}  // namespace stance::telemetry
