#include "idl/runtime/discovery.h"

#include <array>
#include <cstdio>
#include <cstring>

#include "idl/runtime/dds_error.h"

namespace pmesh {
namespace {

std::string guid_hex(const dds_guid_t& guid) {
  std::string out;
  char byte[3];
  for (unsigned char b : guid.v) {
    std::snprintf(byte, sizeof byte, "%02x", b);
    out += byte;
  }
  return out;
}

// Reads (without taking, so the next call sees them again) the alive endpoints of one
// built-in reader.
void read_endpoints(dds_entity_t reader, DiscoveredEndpoint::Kind kind, const dds_guid_t& own,
                    std::vector<DiscoveredEndpoint>& out) {
  constexpr std::size_t kMax = 1024;
  std::array<void*, kMax> buffers{};
  std::array<dds_sample_info_t, kMax> infos{};
  const dds_return_t n =
      dds_read_mask(reader, buffers.data(), infos.data(), kMax, kMax, DDS_ALIVE_INSTANCE_STATE);
  if (n <= 0) return;
  for (dds_return_t i = 0; i < n; ++i) {
    if (!infos[i].valid_data) continue;
    const auto* ep = static_cast<const dds_builtintopic_endpoint_t*>(buffers[i]);
    DiscoveredEndpoint e;
    e.kind = kind;
    if (ep->topic_name) e.topic = ep->topic_name;
    if (ep->type_name) e.type = ep->type_name;
    e.participant = guid_hex(ep->participant_key);
    e.local = std::memcmp(ep->participant_key.v, own.v, sizeof own.v) == 0;
    if (ep->qos) {
      dds_reliability_kind_t reliability{};
      dds_duration_t blocking = 0;
      if (dds_qget_reliability(ep->qos, &reliability, &blocking)) {
        e.reliability = reliability == DDS_RELIABILITY_RELIABLE ? Reliability::Reliable
                                                                : Reliability::BestEffort;
      }
      dds_durability_kind_t durability{};
      if (dds_qget_durability(ep->qos, &durability))
        e.transient_local = durability != DDS_DURABILITY_VOLATILE;
    }
    out.push_back(std::move(e));
  }
  dds_return_loan(reader, buffers.data(), n);
}

}  // namespace

Discovery::Discovery(Participant& participant)
    : participant_(participant),
      publications_(
          check_dds(dds_create_reader(participant.handle(), DDS_BUILTIN_TOPIC_DCPSPUBLICATION,
                                      nullptr, nullptr),
                    "creating DCPSPublication reader")),
      subscriptions_(
          check_dds(dds_create_reader(participant.handle(), DDS_BUILTIN_TOPIC_DCPSSUBSCRIPTION,
                                      nullptr, nullptr),
                    "creating DCPSSubscription reader")) {}

std::vector<DiscoveredEndpoint> Discovery::endpoints() const {
  dds_guid_t own{};
  dds_get_guid(participant_.handle(), &own);
  std::vector<DiscoveredEndpoint> out;
  read_endpoints(publications_.get(), DiscoveredEndpoint::Kind::Writer, own, out);
  read_endpoints(subscriptions_.get(), DiscoveredEndpoint::Kind::Reader, own, out);
  return out;
}

}  // namespace pmesh
