#include "idl/runtime/participant.h"

#include <map>
#include <mutex>

#include "idl/runtime/cyclone_config.h"
#include "idl/runtime/dds_error.h"

namespace pmesh {

// Cyclone allows one explicitly configured domain per id per process; participants of the same
// domain in one process (tests, tools) share it, and the last one out deletes it.
class Participant::Domain {
 public:
  Domain(int id, const std::string& config_text)
      : handle_(check_dds(dds_create_domain(static_cast<dds_domainid_t>(id), config_text.c_str()),
                          "creating DDS domain " + std::to_string(id))) {}
  ~Domain() { dds_delete(handle_); }
  Domain(const Domain&) = delete;
  Domain& operator=(const Domain&) = delete;

  static std::shared_ptr<Domain> get(int id, const ParticipantConfig& config) {
    static std::mutex mutex;
    static std::map<int, std::weak_ptr<Domain>> domains;
    std::lock_guard lock(mutex);
    if (auto existing = domains[id].lock()) return existing;
    auto created = std::make_shared<Domain>(
        id, resolve_cyclone_config(config.cyclone_config_path, config.security_dir,
                                   config.security_identity));
    domains[id] = created;
    return created;
  }

 private:
  dds_entity_t handle_;
};

Participant::Participant(ParticipantConfig config) : config_(std::move(config)) {
  if (config_.domain_id < 0 || config_.domain_id > 230) {
    throw std::invalid_argument("DDS domain id " + std::to_string(config_.domain_id) +
                                " is out of range 0..230 (Cyclone's port numbering)");
  }
  domain_ = Domain::get(config_.domain_id, config_);
  std::string what = "creating DDS participant on domain " + std::to_string(config_.domain_id);
  if (!config_.security_dir.empty()) {
    // Cyclone's security plugins log their reason (an expired certificate, a bad signature, a
    // subject the permissions do not name) just before; say which files they were judging.
    what += " with DDS Security identity '" + config_.security_identity + "' of the set " +
            config_.security_dir + " (refused by the security plugins: see their reason above)";
  }
  participant_ = Entity(check_dds(
      dds_create_participant(static_cast<dds_domainid_t>(config_.domain_id), nullptr, nullptr),
      what));
}

Participant::~Participant() {
  participant_.reset();  // before the domain, which may go with it
}

QosSettings Participant::qos_for(std::string_view topic, QosKind kind,
                                 std::chrono::nanoseconds nominal_period) const {
  return apply_overrides(default_qos(kind, nominal_period), topic, config_.qos_overrides);
}

}  // namespace pmesh
