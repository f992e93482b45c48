// WorldLoader: reads a world YAML file (format in sim_ode/README.md) into a WorldSpec. Every error
// is a WorldFileError whose message names the file, the line and the field, e.g.
//   "worlds/corridor.yaml:14: boxes[2].size: expected 3 numbers [x, y, height]".
#pragma once

#include <stdexcept>
#include <string>

#include "idl/validation/bounded_file.h"
#include "sim_ode/world_spec.h"

namespace pmesh::sim {

class WorldFileError : public std::runtime_error {
 public:
  WorldFileError(std::string file, int line, std::string field, const std::string& what);
  const std::string& file() const { return file_; }
  int line() const { return line_; }  // 1-based; 0 when unknown
  const std::string& field() const { return field_; }

 private:
  std::string file_;
  int line_;
  std::string field_;
};

// Loads and validates a world file: a regular file of at most `max_bytes` (a device or FIFO
// that never ends is refused), every number finite and within its range (sim_ode/README.md),
// the start pose clear of obstacles and inside the walls.
WorldSpec load_world_file(const std::string& path,
                          std::size_t max_bytes = validation::kMaxWorldFileBytes);

// Parses world YAML text; `source_name` is what error messages call it.
WorldSpec parse_world(const std::string& yaml_text, const std::string& source_name);

}  // namespace pmesh::sim
