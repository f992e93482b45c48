// World files: the shipped worlds load, and a bad file's error names the file, line and field.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "sim_ode/world_loader.h"

namespace pmesh::sim {
namespace {

std::string world_path(const std::string& name) {
  return std::string(PMESH_SOURCE_DIR) + "/sim_ode/worlds/" + name;
}

TEST(WorldLoader, ShippedWorldsLoad) {
  for (const char* name :
       {"empty_room.yaml", "corridor.yaml", "cluttered_room.yaml", "narrow_gap.yaml"}) {
    SCOPED_TRACE(name);
    const WorldSpec w = load_world_file(world_path(name));
    EXPECT_FALSE(w.boxes.empty());
    EXPECT_EQ(w.source, world_path(name));
  }
}

TEST(WorldLoader, CorridorIsTwoMetresWideAndTenPlusLong) {
  const WorldSpec w = load_world_file(world_path("corridor.yaml"));
  EXPECT_EQ(w.name, "corridor");
  double left = 0, right = 0, length = 0;
  for (const BoxSpec& b : w.boxes) {
    if (b.name == "left_wall") {
      left = b.y - b.size_y / 2;
      length = b.size_x;
    }
    if (b.name == "right_wall") right = b.y + b.size_y / 2;
  }
  EXPECT_NEAR(left - right, 2.0, 0.01);
  EXPECT_GE(length, 10.0);
  EXPECT_NEAR(w.start.theta, 0.0, 1e-9);  // facing along +x
  EXPECT_FALSE(w.cylinders.empty());
}

TEST(WorldLoader, ReadsEveryField) {
  const WorldSpec w = parse_world(R"(
name: test
gravity: [0, 0, -5]
floor: {friction: 0.7}
start: {x: 1, y: 2, theta_deg: 90}
walls:
  - {name: w, from: [0, 0], to: [0, 4], thickness: 0.2, height: 1}
boxes:
  - {name: b, center: [3, 1], size: [1, 2, 0.5], yaw_deg: 45}
cylinders:
  - {name: c, center: [5, 5], radius: 0.3}
)",
                                  "inline.yaml");
  EXPECT_EQ(w.gravity[2], -5);
  EXPECT_EQ(w.floor_friction, 0.7);
  EXPECT_NEAR(w.start.theta, 1.5707963, 1e-6);
  ASSERT_EQ(w.boxes.size(), 2u);
  EXPECT_TRUE(w.boxes[0].is_wall);
  EXPECT_NEAR(w.boxes[0].y, 2.0, 1e-9);
  EXPECT_NEAR(w.boxes[0].size_x, 4.0, 1e-9);
  EXPECT_NEAR(w.boxes[0].yaw, 1.5707963, 1e-6);
  EXPECT_FALSE(w.boxes[1].is_wall);
  EXPECT_NEAR(w.boxes[1].yaw, 0.7853981, 1e-6);
  ASSERT_EQ(w.cylinders.size(), 1u);
  EXPECT_EQ(w.cylinders[0].radius, 0.3);
  EXPECT_EQ(w.cylinders[0].height, 0.6);  // default
}

// Parses `text` expecting a WorldFileError; returns it.
WorldFileError error_of(const std::string& text) {
  try {
    parse_world(text, "bad.yaml");
  } catch (const WorldFileError& e) {
    return e;
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return WorldFileError("", 0, "", "");
}

TEST(WorldLoader, WrongTypeNamesFileLineAndField) {
  const WorldFileError e = error_of(
      "name: x\nboxes:\n  - {name: a, center: [1, 2], size: [1, 1, 1]}\n"
      "  - {name: b, center: [1, 2], size: [1, tall, 1]}\n");
  EXPECT_EQ(e.file(), "bad.yaml");
  EXPECT_EQ(e.line(), 4);
  EXPECT_EQ(e.field(), "boxes[1].size[1]");
  EXPECT_NE(std::string(e.what()).find("bad.yaml:4: boxes[1].size[1]"), std::string::npos)
      << e.what();
}

TEST(WorldLoader, MissingFieldNamesIt) {
  const WorldFileError e = error_of("cylinders:\n  - name: c\n    center: [0, 0]\n");
  EXPECT_EQ(e.line(), 2);
  EXPECT_EQ(e.field(), "cylinders[0].radius");
  EXPECT_NE(std::string(e.what()).find("missing"), std::string::npos);
}

TEST(WorldLoader, UnknownFieldIsAnError) {
  const WorldFileError e = error_of("name: x\nstart: {x: 0, y: 0}\nwals: []\n");
  EXPECT_EQ(e.line(), 3);
  EXPECT_EQ(e.field(), "wals");
}

TEST(WorldLoader, BadValuesAreErrors) {
  EXPECT_EQ(error_of("boxes:\n  - {center: [0, 0], size: [1, -1, 1]}\n").field(),
            "boxes[0].size[1]");
  EXPECT_EQ(error_of("walls:\n  - {from: [0, 0], to: [0, 0]}\n").field(), "walls[0].to");
  EXPECT_EQ(error_of("gravity: [0, 0]\n").field(), "gravity");
  EXPECT_EQ(error_of("boxes:\n  - {name: a, center: [0, 0], size: [1, 1, 1]}\n"
                     "cylinders:\n  - {name: a, center: [3, 0], radius: 1}\n")
                .line(),
            4);
  EXPECT_EQ(error_of("boxes: 3\n").field(), "boxes");
}

TEST(WorldLoader, SyntaxErrorNamesTheLine) {
  const WorldFileError e = error_of("name: x\nboxes:\n  - {name: a, center: [1, 2\n");
  EXPECT_EQ(e.file(), "bad.yaml");
  EXPECT_GE(e.line(), 3);
}

TEST(WorldLoader, MissingFileNamesIt) {
  try {
    load_world_file("/nonexistent/world.yaml");
    FAIL();
  } catch (const WorldFileError& e) {
    EXPECT_EQ(e.file(), "/nonexistent/world.yaml");
    EXPECT_NE(std::string(e.what()).find("/nonexistent/world.yaml"), std::string::npos);
  }
}

}  // namespace
}  // namespace pmesh::sim
