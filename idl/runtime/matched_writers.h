// The writers a reader is matched with, and the ownership strength each offers: what the bridge
// needs to warn that several WheelCommand writers share the top strength (DDS then obeys the one
// with the lowest GUID, which is an accident, not a decision).
#pragma once

#include <dds/dds.h>

#include <cstdint>
#include <string>
#include <vector>

namespace pmesh {

struct MatchedWriter {
  uint64_t handle = 0;  // the publication handle samples carry in their sample info
  std::string guid;     // the writer's GUID, hex
  int strength = 0;     // its ownership strength (0 when it offers none)
};

// Every writer matched with `reader` now; empty when the reader is invalid.
std::vector<MatchedWriter> matched_writers(dds_entity_t reader);

}  // namespace pmesh
