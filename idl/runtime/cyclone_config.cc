#include "idl/runtime/cyclone_config.h"

#include <dds/dds.h>
#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "idl/runtime/internal/loopback_profile.h"
#include "idl/security/security_set.h"

#ifndef PMESH_DDS_SECURITY_PLUGIN_DIR
#define PMESH_DDS_SECURITY_PLUGIN_DIR ""
#endif

namespace pmesh {

const std::string& loopback_cyclone_config() {
  static const std::string text(internal::kLoopbackProfileXml);
  return text;
}

std::string resolve_cyclone_config(const std::string& path) {
  std::string file = path;
  if (file.empty()) {
    if (const char* env = std::getenv("PMESH_CDDS_CONFIG"); env && *env) file = env;
  }
  if (file.empty()) return loopback_cyclone_config();
  std::ifstream in(file);
  if (!in) throw std::runtime_error("Cyclone DDS config '" + file + "': cannot be opened");
  std::ostringstream text;
  text << in.rdbuf();
  if (text.str().find("<CycloneDDS") == std::string::npos) {
    throw std::runtime_error("Cyclone DDS config '" + file +
                             "': no <CycloneDDS> element; not a Cyclone config file");
  }
  return text.str();
}

std::string resolve_cyclone_config(const std::string& path, const std::string& security_dir,
                                   const std::string& identity) {
  std::string text = resolve_cyclone_config(path);
  if (security_dir.empty()) return text;
  const SecuritySet set(security_dir, identity);
  const SecurityPlugins plugins = SecurityPlugins::in_directory(security_plugin_dir());
  return SecuritySet::with_security(text, set.security_element(plugins));
}

std::string security_plugin_dir() {
  namespace fs = std::filesystem;
  std::vector<std::string> candidates;
  if (const char* env = std::getenv("PMESH_DDS_SECURITY_PLUGIN_DIR"); env && *env) {
    candidates.emplace_back(env);
  } else {
    if (*PMESH_DDS_SECURITY_PLUGIN_DIR) candidates.emplace_back(PMESH_DDS_SECURITY_PLUGIN_DIR);
    // Where this process's libddsc really is: the robot's install may differ from the build host.
    Dl_info info{};
    if (dladdr(reinterpret_cast<void*>(&dds_create_domain), &info) && info.dli_fname) {
      const fs::path lib_dir = fs::path(info.dli_fname).parent_path();
      candidates.push_back((lib_dir / "libddsc0debian").string());
      candidates.push_back(lib_dir.string());
    }
  }
  std::string looked;
  for (const auto& dir : candidates) {
    std::error_code ec;
    if (fs::exists(fs::path(dir) / "libdds_security_auth.so", ec)) return dir;
    looked += (looked.empty() ? "" : ", ") + dir;
  }
  throw SecuritySetError(
      "Cyclone DDS security plugins (libdds_security_auth.so, _ac.so, _crypto.so) not found; "
      "looked in " +
      (looked.empty() ? std::string("no directory") : looked) +
      " (Debian package libddsc0debian; or set PMESH_DDS_SECURITY_PLUGIN_DIR)");
}

}  // namespace pmesh
