// The flags every mesh program shares: --domain, --robot, --cdds-config, --security,
// --security-identity, --log-level, --qos, --help and --version.
#pragma once

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

#include "idl/runtime/participant.h"

namespace pmesh {

struct CommonOptions {
  int domain = 0;
  std::string robot = "pioneer";
  std::string cdds_config;  // empty: PMESH_CDDS_CONFIG, else the built-in loopback profile
  std::string log_level = "info";
  std::vector<std::string> qos;   // raw --qos specs, parsed by participant_config()
  std::string security_dir;       // DDS Security set (make-security-set); empty: no security
  std::string security_identity;  // the identity in it; add_common_options sets the program's

  // The participant configuration these flags describe; throws std::invalid_argument on a bad
  // --qos spec.
  ParticipantConfig participant_config() const;
};

// Adds the common flags to `app`, with --version printing `program` and the project version.
void add_common_options(CLI::App& app, CommonOptions& options, const std::string& program);

// The project version, e.g. "0.1.0".
const char* project_version();

}  // namespace pmesh
