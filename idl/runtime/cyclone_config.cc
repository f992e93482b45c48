#include "idl/runtime/cyclone_config.h"

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "idl/runtime/internal/loopback_profile.h"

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

}  // namespace pmesh
