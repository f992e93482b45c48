// WorldGenerator: random worlds of four kinds for the avoidance benchmark, each a pure function of
// its kind and seed (its own random numbers, not the standard library's distributions, so the same
// seed gives the same world on every platform), and each valid (WorldValidity): when a draw is not,
// the next draw of the same seed is taken. Every generated world has a goal.
//   corridor  10-16 m long, 1.6-3 m wide, staggered boxes and cylinders; sometimes a person
//             crossing it (0.5 m/s) or a trolley pushed along it
//   room      6-10 m square, clutter of random boxes and cylinders (sizes, orientations) at a
//             density of 4-10 % of the floor; start and goal in opposite corners
//   doorways  two to four rooms in a row, joined by openings 0.7-1.2 m wide (kept as doors)
//   office    a corridor with rooms on both sides, doors 0.8-1.1 m wide, the goal in a far room;
//             sometimes a person walking along the corridor
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "sim_ode/world_spec.h"
#include "sim_ode/world_validity.h"

namespace pmesh::sim {

enum class WorldKind { Corridor, Room, Doorways, Office };

const char* to_string(WorldKind kind);
std::optional<WorldKind> parse_world_kind(const std::string& text);

struct GeneratorOptions {
  bool movers = true;  // false: no moving obstacles in any kind
  GridOptions grid;    // the validity check's
  int max_draws = 200;
};

struct GeneratedWorld {
  WorldSpec spec;
  int draws = 1;  // how many draws it took to get a valid world
  double route_length_m = 0;
};

// Throws std::runtime_error when no valid world came in max_draws draws.
GeneratedWorld generate_world(WorldKind kind, uint64_t seed, const GeneratorOptions& options = {});

}  // namespace pmesh::sim
