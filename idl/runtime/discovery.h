// Discovery: the writers and readers DDS has discovered in the domain, from its built-in
// discovery topics (DCPSPublication for writers, DCPSSubscription for readers). pmesh-topic list
// shows them; tests use them to see that an endpoint exists.
#pragma once

#include <string>
#include <vector>

#include "idl/runtime/entity.h"
#include "idl/runtime/participant.h"
#include "idl/runtime/qos_profile.h"

namespace pmesh {

struct DiscoveredEndpoint {
  enum class Kind { Writer, Reader };
  Kind kind = Kind::Writer;
  std::string topic;        // topic name, e.g. "SonarScan"
  std::string type;         // type name as DDS knows it, e.g. "pmesh::SonarScan"
  std::string participant;  // the GUID of the endpoint's participant, in hex
  bool local = false;       // belongs to the participant doing the discovering
  Reliability reliability = Reliability::BestEffort;
  bool transient_local = false;
};

class Discovery {
 public:
  // Starts listening to the discovery topics; what was discovered before is included too.
  explicit Discovery(Participant& participant);

  // The endpoints alive now (ones that went away are left out), writers first.
  std::vector<DiscoveredEndpoint> endpoints() const;

 private:
  Participant& participant_;
  Entity publications_;
  Entity subscriptions_;
};

}  // namespace pmesh
