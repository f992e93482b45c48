// Which Cyclone DDS configuration a participant uses.
//
// The network rule: by default every process of the mesh uses the loopback profile
// (deploy/cyclonedds/loopback.xml: interface lo, multicast off, unicast discovery to 127.0.0.1),
// compiled into the binaries so that nothing can fall back to Cyclone's default of joining every
// interface with multicast. A different profile (deploy/cyclonedds/lan.xml for a real robot) is
// opt-in, with --cdds-config FILE or the PMESH_CDDS_CONFIG environment variable.
// CYCLONEDDS_URI is deliberately not consulted.
//
// DDS Security is opt-in too: with a security set (--security DIR) the configuration gets a
// <Security> section naming one identity's files (idl/security/security_set.h).
#pragma once

#include <string>

namespace pmesh {

// The loopback profile as XML text.
const std::string& loopback_cyclone_config();

// The configuration text to hand Cyclone: the file at `path` when given, else the file named by
// PMESH_CDDS_CONFIG, else the loopback profile. Throws std::runtime_error naming the file when it
// cannot be read.
std::string resolve_cyclone_config(const std::string& path);

// As above, plus the <Security> section of `identity` in the security set at `security_dir` when
// that is not empty. Throws SecuritySetError (a std::runtime_error) naming the file when the set
// or Cyclone's security plugins cannot be used.
std::string resolve_cyclone_config(const std::string& path, const std::string& security_dir,
                                   const std::string& identity);

// The directory of Cyclone's security plugins: PMESH_DDS_SECURITY_PLUGIN_DIR when set, else the
// one found when the project was configured, else next to the loaded libddsc (Debian keeps them
// in libddsc0debian/ there). Throws SecuritySetError listing where it looked.
std::string security_plugin_dir();

}  // namespace pmesh
