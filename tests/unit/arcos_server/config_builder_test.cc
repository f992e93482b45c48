// The CONFIG reply's fields that say what the simulated robot is fitted with.
#include "sim_ode/arcos_server/internal/config_builder.h"

#include <gtest/gtest.h>

namespace pmesh::sim::internal {
namespace {

TEST(ConfigBuilder, TheGyroTypeSaysWhetherTheFirmwareCorrectsTheHeadingWithAGyro) {
  ArcosServerConfig server;
  EXPECT_EQ(build_config(server, MotionSettings{}).gyro_type, 0);
  server.has_gyro = true;
  // 2: the gyro is used by the microcontroller, so an ARIA client leaves the SIP's heading alone.
  EXPECT_EQ(build_config(server, MotionSettings{}).gyro_type, 2);
}

TEST(ConfigBuilder, NameSerialAndSonarsAreThoseOfTheSimulatedP3at) {
  ArcosServerConfig server;
  server.robot_name = "r1";
  const arcos::ConfigPacket c = build_config(server, MotionSettings{});
  EXPECT_EQ(c.name, "r1");
  EXPECT_EQ(c.serial, "SIM");
  EXPECT_EQ(c.subtype, "p3at");
  EXPECT_EQ(c.front_sonar, 1);
  EXPECT_EQ(c.rear_sonar, 1);
}

}  // namespace
}  // namespace pmesh::sim::internal
