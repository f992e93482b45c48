// The bump rings: which segment a contact presses (BumpRings alone), and on the simulated robot
// the flags rising when it touches a post and falling once it backs away.
#include "sim_ode/bump_rings.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sim_ode/simulation.h"

namespace pmesh::sim {
namespace {

TEST(BumpRings, SegmentsRunFromTheLeftToTheRightOnBothRings) {
  BumpRings rings;
  // Robot at (1, 2) facing +y: its front face is at y = 2.254, its left is -x.
  const Pose2D robot{1.0, 2.0, std::numbers::pi / 2};
  rings.on_contacts({{1.0 - 0.22, 2.254, 0}, {1.0, 2.25, 0}}, robot);  // front-left, front-centre
  BumperState b = rings.now();
  EXPECT_EQ(b.front, 0b00101);
  EXPECT_EQ(b.rear, 0);
  rings.on_contacts({{1.0 + 0.24, 2.0 - 0.254, 0}}, robot);  // rear, on the robot's right
  EXPECT_EQ(rings.now().rear, 0b10000);
  EXPECT_EQ(rings.now().front, 0);
  rings.on_contacts({{1.0 - 0.2485, 2.0, 0}}, robot);  // the middle of the left side: no ring
  EXPECT_EQ(rings.now().front, 0);
  EXPECT_EQ(rings.now().rear, 0);
  // Everything since the last take, then only what goes on.
  b = rings.take();
  EXPECT_EQ(b.front, 0b00101);
  EXPECT_EQ(b.rear, 0b10000);
  b = rings.take();
  EXPECT_EQ(b.front, 0);
  EXPECT_EQ(b.rear, 0);
}

WorldSpec posts() {
  WorldSpec w;
  w.name = "posts";
  w.cylinders.push_back({"ahead", 1.0, 0.0, 0.05, 0.5});     // in front, centred
  w.cylinders.push_back({"behind", -1.0, 0.18, 0.05, 0.5});  // behind, off to the left
  return w;
}

TEST(BumpRings, FlagRisesOnContactAndFallsAfter) {
  Simulation sim(posts());
  sim.set_velocity(300);
  uint8_t front = 0;
  double touched_at = -1;
  for (int i = 0; i < 60 && touched_at < 0; ++i) {
    sim.run_for(0.1);
    front = sim.take_telemetry().front_bumpers;
    if (front) touched_at = sim.sim_seconds();
  }
  ASSERT_GT(touched_at, 0) << "never touched the post";
  // The post's near side is 0.95 m ahead of the centre, the face 0.254 m: touched at 0.7 m.
  EXPECT_NEAR(sim.truth_state().pose.x, 0.95 - 0.254, 0.03);
  EXPECT_EQ(front, 0b00100);  // the centre segment
  // Back away (the set point ramps down from the 300 mm/s it was pushing with first).
  sim.set_velocity(-200);
  sim.run_for(2.5);
  sim.take_telemetry();  // the SIP that may still carry the last touch
  sim.run_for(0.1);
  EXPECT_EQ(sim.take_telemetry().front_bumpers, 0);
  EXPECT_FALSE(sim.truth_state().in_contact);

  // Now backwards onto the other post: the rear ring, its left segment.
  uint8_t rear = 0;
  for (int i = 0; i < 100 && !rear; ++i) {
    sim.run_for(0.1);
    rear = sim.take_telemetry().rear_bumpers;
  }
  EXPECT_EQ(rear, 0b00001);
  sim.set_velocity(200);
  sim.run_for(2.5);
  sim.take_telemetry();
  sim.run_for(0.1);
  EXPECT_EQ(sim.take_telemetry().rear_bumpers, 0);
}

}  // namespace
}  // namespace pmesh::sim
