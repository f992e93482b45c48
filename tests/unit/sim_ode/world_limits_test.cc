// World files and start poses that parse but make no sense: numbers out of range, a start
// inside a box or outside the walls, a "file" that never ends.
#include <gtest/gtest.h>

#include <string>

#include "sim_ode/start_pose_check.h"
#include "sim_ode/world_loader.h"

namespace pmesh::sim {
namespace {

const char* kRoom = R"(
name: room
start: {x: 0, y: 0}
walls:
  - {from: [-3, -3], to: [3, -3]}
  - {from: [3, -3], to: [3, 3]}
  - {from: [3, 3], to: [-3, 3]}
  - {from: [-3, 3], to: [-3, -3]}
boxes:
  - {name: crate, center: [1.5, 0], size: [0.6, 0.6, 0.5]}
)";

std::string error_of(const std::string& text) {
  try {
    parse_world(text, "w.yaml");
  } catch (const WorldFileError& e) {
    return e.what();
  }
  return {};
}

TEST(WorldLimits, TheRoomLoads) {
  EXPECT_EQ(error_of(kRoom), "");
}

TEST(WorldLimits, StartInsideABoxIsRefusedWithFileLineAndField) {
  std::string text = kRoom;
  text.replace(text.find("{x: 0, y: 0}"), 12, "{x: 1.4, y: 0.1}");
  const std::string e = error_of(text);
  EXPECT_NE(e.find("w.yaml:3: start: "), std::string::npos) << e;
  EXPECT_NE(e.find("overlaps obstacle 'crate'"), std::string::npos) << e;
}

TEST(WorldLimits, StartTouchingABoxIsRefused) {
  // The body is 0.508 m long: its nose at 1.2 + 0.254 is inside the crate (from 1.2).
  std::string text = kRoom;
  text.replace(text.find("{x: 0, y: 0}"), 12, "{x: 1.0, y: 0}");
  EXPECT_NE(error_of(text).find("overlaps obstacle 'crate'"), std::string::npos);
}

TEST(WorldLimits, StartOutsideTheWallsIsRefused) {
  std::string text = kRoom;
  text.replace(text.find("{x: 0, y: 0}"), 12, "{x: 40, y: 0}");
  const std::string e = error_of(text);
  EXPECT_NE(e.find("outside the world"), std::string::npos) << e;
}

TEST(WorldLimits, TheDefaultStartIsCheckedToo) {
  std::string text = kRoom;
  text.replace(text.find("start: {x: 0, y: 0}\n"), 20, "");
  text.replace(text.find("[1.5, 0]"), 8, "[0, 0]");
  const std::string e = error_of(text);
  EXPECT_NE(e.find("start"), std::string::npos) << e;
  EXPECT_NE(e.find("overlaps obstacle 'crate'"), std::string::npos) << e;
}

TEST(WorldLimits, NumbersOutOfRangeNameTheFieldAndTheRange) {
  std::string text = kRoom;
  text.replace(text.find("[0.6, 0.6, 0.5]"), 15, "[0.6, -0.6, 0.5]");
  std::string e = error_of(text);
  EXPECT_NE(e.find("boxes[0].size[1]: -0.6 is not a finite number within (0, 1000] m"),
            std::string::npos)
      << e;
  text = kRoom;
  text.replace(text.find("{x: 0, y: 0}"), 12, "{x: 0, y: 0, theta_deg: 1e300}");
  e = error_of(text);
  EXPECT_NE(e.find("start.theta_deg"), std::string::npos) << e;
  EXPECT_NE(e.find("[-3600, 3600] degrees"), std::string::npos) << e;
  for (const char* bad : {".nan", ".inf", "-.inf", "1e400"}) {
    text = kRoom;
    text.replace(text.find("{x: 0, y: 0}"), 12, std::string("{x: ") + bad + ", y: 0}");
    e = error_of(text);
    EXPECT_NE(e.find("w.yaml:3: start.x"), std::string::npos) << bad << ": " << e;
  }
}

TEST(WorldLimits, ADeviceThatNeverEndsIsRefused) {
  try {
    load_world_file("/dev/zero");
    FAIL() << "/dev/zero loaded";
  } catch (const WorldFileError& e) {
    EXPECT_NE(std::string(e.what()).find("not a regular file"), std::string::npos) << e.what();
  }
}

TEST(WorldLimits, AFileOverTheLimitIsRefused) {
  const std::string path = std::string(PMESH_SOURCE_DIR) + "/sim_ode/worlds/corridor.yaml";
  EXPECT_NO_THROW(load_world_file(path));
  EXPECT_THROW(load_world_file(path, 16), WorldFileError);
}

TEST(StartPose, ClearInTheOpenAndInAnOpenWorld) {
  WorldSpec open;
  EXPECT_EQ(start_pose_problem(open, {100, 100, 0}), "");
  const WorldSpec room = parse_world(kRoom, "w.yaml");
  EXPECT_EQ(start_pose_problem(room, {-1, -1, 0.5}), "");
  EXPECT_NE(start_pose_problem(room, {1.5, 0, 0}), "");
}

}  // namespace
}  // namespace pmesh::sim
