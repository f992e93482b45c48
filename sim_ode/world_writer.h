// WorldWriter: a WorldSpec written back as an ordinary world YAML file (the format world_loader
// reads, sim_ode/README.md), so that a generated world can be replayed, edited and kept as test
// data. Numbers are written in millimetres' precision (three decimals) and degrees; the camera
// section is not written (generated worlds use the default camera).
#pragma once

#include <string>

#include "sim_ode/world_spec.h"

namespace pmesh::sim {

std::string world_to_yaml(const WorldSpec& spec, const std::string& comment = "");

// Throws std::runtime_error naming the file when it cannot be written.
void write_world_file(const std::string& path, const WorldSpec& spec,
                      const std::string& comment = "");

}  // namespace pmesh::sim
