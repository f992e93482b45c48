// Which Cyclone DDS configuration a participant uses.
//
// The network rule: by default every process of the mesh uses the loopback profile
// (deploy/cyclonedds/loopback.xml: interface lo, multicast off, unicast discovery to 127.0.0.1),
// compiled into the binaries so that nothing can fall back to Cyclone's default of joining every
// interface with multicast. A different profile (deploy/cyclonedds/lan.xml for a real robot) is
// opt-in, with --cdds-config FILE or the PMESH_CDDS_CONFIG environment variable.
// CYCLONEDDS_URI is deliberately not consulted.
#pragma once

#include <string>

namespace pmesh {

// The loopback profile as XML text.
const std::string& loopback_cyclone_config();

// The configuration text to hand Cyclone: the file at `path` when given, else the file named by
// PMESH_CDDS_CONFIG, else the loopback profile. Throws std::runtime_error naming the file when it
// cannot be read.
std::string resolve_cyclone_config(const std::string& path);

}  // namespace pmesh
