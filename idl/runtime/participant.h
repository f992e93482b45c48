// Participant: a process's membership of one DDS domain, with the Cyclone configuration it was
// given, the robot it speaks for and the QoS overrides from its command line. Topics, readers and
// writers are created from it and die with it.
#pragma once

#include <dds/dds.h>

#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include "idl/runtime/entity.h"
#include "idl/runtime/qos_profile.h"

namespace pmesh {

struct ParticipantConfig {
  int domain_id = 0;
  std::string cyclone_config_path;  // empty: PMESH_CDDS_CONFIG, else the built-in loopback profile
  std::string robot = "pioneer";    // default key for samples this process writes
  std::vector<QosOverride> qos_overrides;
  // DDS Security: the set's directory (empty: no security) and the identity in it. The first
  // participant of a domain in a process decides; later ones share its configuration.
  std::string security_dir;
  std::string security_identity;
};

class Participant {
 public:
  explicit Participant(ParticipantConfig config);
  ~Participant();
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;

  dds_entity_t handle() const { return participant_.get(); }
  const ParticipantConfig& config() const { return config_; }
  const std::string& robot() const { return config_.robot; }

  // The QoS a topic of this kind gets here: its profile with this process's overrides applied.
  QosSettings qos_for(std::string_view topic, QosKind kind,
                      std::chrono::nanoseconds nominal_period) const;

 private:
  class Domain;
  ParticipantConfig config_;
  std::shared_ptr<Domain> domain_;  // shared by the participants of one domain in this process
  Entity participant_;
};

}  // namespace pmesh
