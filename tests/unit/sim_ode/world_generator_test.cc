// World generation for the avoidance benchmark: every kind valid for many seeds, deterministic,
// written as an ordinary world file that loads back to the same world; the free-space grid's
// route check on hand-made worlds.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>

#include "sim_ode/free_space_grid.h"
#include "sim_ode/route_width.h"
#include "sim_ode/world_generator.h"
#include "sim_ode/world_loader.h"
#include "sim_ode/world_validity.h"
#include "sim_ode/world_writer.h"

namespace pmesh::sim {
namespace {

constexpr WorldKind kKinds[] = {WorldKind::Corridor, WorldKind::Room, WorldKind::Doorways,
                                WorldKind::Office};

// A 6 x 4 m room split at x = 3 by a wall with an opening of `gap` metres centred at y = 2.
WorldSpec split_room(double gap) {
  const std::string yaml = R"(
name: split
start: {x: 1, y: 2, theta_deg: 0}
goal: {x: 5, y: 2}
walls:
  - {from: [0, 0], to: [6, 0]}
  - {from: [0, 4], to: [6, 4]}
  - {from: [0, 0], to: [0, 4]}
  - {from: [6, 0], to: [6, 4]}
  - {from: [3, 0], to: [3, )" +
                           std::to_string(2 - gap / 2) +
                           R"(]}
  - {from: [3, )" + std::to_string(2 + gap / 2) +
                           R"(], to: [3, 4]}
)";
  return parse_world(yaml, "split.yaml");
}

TEST(FreeSpaceGrid, AGapNarrowerThanTheRobotHasNoRouteAWiderOneHas) {
  const WorldValidity validity;
  // The wall is 0.1 m thick; the opening's width is between the wall pieces' ends.
  EXPECT_FALSE(validity.check(split_room(0.45)).ok);
  const Validity wide = validity.check(split_room(0.8));
  EXPECT_TRUE(wide.ok) << wide.problem;
  EXPECT_NEAR(wide.route_length_m, 4.0, 0.3);
  const Validity v = validity.check(split_room(0.45));
  EXPECT_NE(v.problem.find("no route"), std::string::npos) << v.problem;
}

TEST(RouteWidth, TheWidestRoutesNarrowestPlaceIsTheOpening) {
  for (double gap : {0.6, 1.0, 1.5}) {
    const auto r = widest_route(split_room(gap));
    ASSERT_TRUE(r) << gap;
    EXPECT_NEAR(r->width_m, gap, 0.1) << gap;  // within two grid cells
    EXPECT_NEAR(r->length_m, 4.0, 0.4) << gap;
  }
  // Wider than the rooms themselves allow: capped at the search's top.
  EXPECT_LE(widest_route(split_room(3.0))->width_m, 4.0 + 1e-9);
}

TEST(RouteWidth, NoGoalNoRoute) {
  WorldSpec spec = split_room(1.0);
  spec.goal.reset();
  EXPECT_FALSE(widest_route(spec));
}

TEST(FreeSpaceGrid, ReachableAreaStopsAtWalls) {
  const FreeSpaceGrid grid(split_room(0.3));  // closed: the robot cannot pass
  const auto seen = grid.reachable_from({1, 2});
  int left = 0, right = 0;
  for (int iy = 0; iy < grid.height(); ++iy)
    for (int ix = 0; ix < grid.width(); ++ix)
      if (seen[ix + iy * grid.width()]) (grid.centre_x(ix) < 3 ? left : right)++;
  EXPECT_GT(left, 0);
  EXPECT_EQ(right, 0);
}

TEST(WorldGenerator, EveryKindIsValidDeterministicAndRoundTrips) {
  const WorldValidity validity;
  for (WorldKind kind : kKinds) {
    for (uint64_t seed = 1; seed <= 12; ++seed) {
      SCOPED_TRACE(std::string(to_string(kind)) + " seed " + std::to_string(seed));
      const GeneratedWorld a = generate_world(kind, seed);
      const GeneratedWorld b = generate_world(kind, seed);
      const std::string text = world_to_yaml(a.spec);
      EXPECT_EQ(text, world_to_yaml(b.spec));
      ASSERT_TRUE(a.spec.goal);
      // The file loads (the loader's own checks) and says the same thing again.
      const WorldSpec loaded = parse_world(text, "generated.yaml");
      EXPECT_EQ(world_to_yaml(loaded), text);
      const Validity v = validity.check(loaded);
      EXPECT_TRUE(v.ok) << v.problem;
      EXPECT_GT(v.route_length_m, 3.0);
      EXPECT_EQ(loaded.kind, to_string(kind));
      EXPECT_EQ(loaded.seed, seed);
    }
  }
}

TEST(WorldGenerator, SeedsGiveDifferentWorlds) {
  for (WorldKind kind : kKinds) {
    std::set<std::string> texts;
    for (uint64_t seed = 1; seed <= 10; ++seed)
      texts.insert(world_to_yaml(generate_world(kind, seed).spec));
    EXPECT_EQ(texts.size(), 10u) << to_string(kind);
  }
}

TEST(WorldGenerator, KindsKeepTheirDimensions) {
  for (uint64_t seed = 1; seed <= 20; ++seed) {
    const WorldSpec corridor = generate_world(WorldKind::Corridor, seed).spec;
    // The side walls' centres are half a thickness outside the inner faces.
    double top = -1e9, bottom = 1e9;
    for (const BoxSpec& b : corridor.boxes)
      if (b.is_wall && std::abs(std::sin(b.yaw)) < 0.01) {
        top = std::max(top, b.y);
        bottom = std::min(bottom, b.y);
      }
    EXPECT_GE(top - bottom - 0.1, 1.6 - 1e-6) << seed;
    EXPECT_LE(top - bottom - 0.1, 3.0 + 1e-6) << seed;

    const WorldSpec doorways = generate_world(WorldKind::Doorways, seed).spec;
    ASSERT_FALSE(doorways.doors.empty());
    for (const DoorSpec& d : doorways.doors) {
      const double w = std::hypot(d.b.x - d.a.x, d.b.y - d.a.y);
      EXPECT_GE(w, 0.7 - 1e-3);
      EXPECT_LE(w, 1.2 + 1e-3);
    }
    const WorldSpec office = generate_world(WorldKind::Office, seed).spec;
    EXPECT_GE(office.doors.size(), 4u);
    for (const DoorSpec& d : office.doors) {
      const double w = std::hypot(d.b.x - d.a.x, d.b.y - d.a.y);
      EXPECT_GE(w, 0.8 - 1e-3);
      EXPECT_LE(w, 1.1 + 1e-3);
    }
  }
}

TEST(WorldGenerator, MoversCanBeLeftOut) {
  GeneratorOptions no_movers;
  no_movers.movers = false;
  int with = 0;
  for (uint64_t seed = 1; seed <= 20; ++seed) {
    with += static_cast<int>(generate_world(WorldKind::Corridor, seed).spec.movers.size());
    EXPECT_TRUE(generate_world(WorldKind::Corridor, seed, no_movers).spec.movers.empty());
  }
  EXPECT_GT(with, 0);
}

TEST(WorldGenerator, KindNames) {
  for (WorldKind kind : kKinds)
    EXPECT_EQ(parse_world_kind(to_string(kind)), kind);
  EXPECT_FALSE(parse_world_kind("maze"));
}

}  // namespace
}  // namespace pmesh::sim
