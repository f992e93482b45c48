// Where a program finds the data it ships with (worlds, rule bases, Cyclone profiles, deploy
// profiles), without any path of the machine it was built on compiled in.
//
// The data directory is, in order: $PMESH_DATA_DIR when set, else <executable's dir>/../share/
// pioneer-mesh. `cmake --install` lays data out there (FHS: <prefix>/bin, <prefix>/share/
// pioneer-mesh/{worlds,rules,cyclonedds,profiles}), and the build tree mirrors that layout
// (build/bin and build/share/pioneer-mesh, whose folders link to the source folders), so a
// program finds its data the same way in both.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace pmesh {

// The data directory (it may not exist).
std::filesystem::path data_dir();

// A data file by its path in the data directory, e.g. "worlds/corridor.yaml"; nullopt when there
// is no such file.
std::optional<std::filesystem::path> find_data_file(std::string_view relative);

// A file named on the command line: as given when it exists (absolute, or relative to the working
// directory), else the file of that name in the data directory's `kind` folder ("worlds",
// "rules"). Throws std::runtime_error naming `flag` and every place looked in.
std::filesystem::path resolve_data_file(const std::string& given, std::string_view kind,
                                        std::string_view flag);

}  // namespace pmesh
