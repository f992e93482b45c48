#include "idl/service/data_files.h"

#include <unistd.h>

#include <cstdlib>
#include <stdexcept>
#include <system_error>

namespace pmesh {
namespace fs = std::filesystem;

namespace {

fs::path executable_dir() {
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::path() : self.parent_path();
}

}  // namespace

fs::path data_dir() {
  if (const char* env = std::getenv("PMESH_DATA_DIR"); env != nullptr && *env != '\0') {
    return fs::path(env);
  }
  return executable_dir() / ".." / "share" / "pioneer-mesh";
}

std::optional<fs::path> find_data_file(std::string_view relative) {
  std::error_code ec;
  const fs::path candidate = (data_dir() / relative).lexically_normal();
  if (fs::is_regular_file(candidate, ec)) return candidate;
  return std::nullopt;
}

fs::path resolve_data_file(const std::string& given, std::string_view kind, std::string_view flag) {
  std::error_code ec;
  if (fs::exists(given, ec)) return fs::path(given);
  const fs::path as_given(given);
  if (!as_given.is_absolute()) {
    // "corridor.yaml", or a path into the source tree such as "sim_ode/worlds/corridor.yaml".
    for (const fs::path& name : {as_given, as_given.filename()}) {
      if (auto found = find_data_file((fs::path(kind) / name).string())) return *found;
    }
  }
  throw std::runtime_error(std::string(flag) + " " + given +
                           ": no such file (looked in the working directory and in " +
                           (data_dir() / kind).lexically_normal().string() + ")");
}

}  // namespace pmesh
