// NewFirings and MotionWatch: each reading is counted once, and a standing robot tells what moves
// in front of it from what stands still.
#include <gtest/gtest.h>

#include <array>

#include "services/fuzzy_controller/motion_watch.h"
#include "services/fuzzy_controller/new_firings.h"
#include "test_scans.h"

namespace pmesh::fuzzy {
namespace {

using testing::kNow;

// A scan at kNow + t_s whose readings all fired just then (age 0).
SonarSnapshot scan_at(double t_s, const std::array<double, 8>& front) {
  SonarSnapshot s = testing::scan(front, 0.0);
  s.stamp_ns = kNow + static_cast<int64_t>(t_s * 1e9);
  return s;
}

OdometrySnapshot at(double x_m, double theta_rad = 0) {
  OdometrySnapshot p;
  p.x_m = x_m;
  p.theta_rad = theta_rad;
  return p;
}

constexpr std::array<double, 8> kRoom = {1.5, 1.5, 2, 2, 2, 2, 1.5, 1.5};

TEST(NewFirings, AReadingSeenAgainOlderInTheNextScanIsTakenOnce) {
  NewFirings firings;
  SonarSnapshot first = scan_at(0, kRoom);
  ASSERT_TRUE(firings.take(first.readings[3], first));
  // 0.1 s later the same reading, 0.1 s old, fired at the same time.
  SonarSnapshot again = scan_at(0.1, kRoom);
  again.readings[3].age_s = 0.1;
  EXPECT_FALSE(firings.take(again.readings[3], again));
  // A new firing of the transducer is taken.
  SonarSnapshot next = scan_at(0.32, kRoom);
  EXPECT_TRUE(firings.take(next.readings[3], next));
  // A transducer number out of range is never a reading.
  next.readings[3].index = 300;
  EXPECT_FALSE(firings.take(next.readings[3], next));
}

TEST(MotionWatch, AStillSceneBeforeAStandingRobotDoesNotMove) {
  MotionWatch watch;
  for (int i = 0; i < 5; ++i)
    EXPECT_TRUE(watch.update(scan_at(0.32 * i, kRoom), at(0)));
  EXPECT_EQ(watch.motions(), 0);
  EXPECT_EQ(watch.readings(3), 5);
  EXPECT_EQ(watch.readings_since_motion(3), 5);
  for (int k = 0; k < 8; ++k)
    EXPECT_FALSE(watch.occluded(k)) << k;
}

TEST(MotionWatch, SomethingSteppingIntoAConeIsMotionAndStandsBeforeTheBackground) {
  MotionWatch watch;
  watch.update(scan_at(0, kRoom), at(0));
  watch.update(scan_at(0.32, kRoom), at(0));
  std::array<double, 8> walker = kRoom;
  walker[3] = 0.8;  // a person before sonar 3, nearer than the wall behind
  watch.update(scan_at(0.64, walker), at(0));
  EXPECT_EQ(watch.motions(), 1);
  EXPECT_EQ(watch.motions(3), 1);
  EXPECT_EQ(watch.motions(4), 0);
  EXPECT_TRUE(watch.occluded(3));
  EXPECT_DOUBLE_EQ(watch.range_m(3), 0.8);
  EXPECT_DOUBLE_EQ(watch.background_m(3), 2.0);
  EXPECT_EQ(watch.readings_since_motion(2), 0);  // any motion restarts every count
  // It walks on: the wall is back, which is motion too, and nothing occludes the cone.
  watch.update(scan_at(0.96, kRoom), at(0));
  EXPECT_EQ(watch.motions(3), 2);
  EXPECT_FALSE(watch.occluded(3));
}

TEST(MotionWatch, AMovingRobotForgetsAndBeginsAgainWhereItStands) {
  MotionWatch watch;
  watch.update(scan_at(0, kRoom), at(0));
  std::array<double, 8> walker = kRoom;
  walker[3] = 0.8;
  watch.update(scan_at(0.32, walker), at(0));
  ASSERT_EQ(watch.motions(), 1);
  // Driving 5 cm: the readings from here are not comparable with the earlier ones.
  EXPECT_FALSE(watch.update(scan_at(0.64, kRoom), at(0.05)));
  EXPECT_FALSE(watch.still());
  EXPECT_EQ(watch.motions(), 0);
  EXPECT_EQ(watch.readings(3), 0);
  EXPECT_FALSE(watch.occluded(3));
  // Standing there, it watches again.
  EXPECT_TRUE(watch.update(scan_at(0.96, kRoom), at(0.05)));
  EXPECT_EQ(watch.readings(3), 1);
  // Turning 0.05 rad on the spot is moving too.
  EXPECT_FALSE(watch.update(scan_at(1.28, kRoom), at(0.05, 0.05)));
}

TEST(MotionWatch, AReadingFiredBeforeTheRobotStoodIsNotTaken) {
  MotionWatch watch;
  watch.update(scan_at(0, kRoom), at(0));
  SonarSnapshot late = scan_at(0.5, kRoom);
  watch.update(late, at(0.2));  // moved: the watch begins again at 0.5 s
  SonarSnapshot old = scan_at(0.6, kRoom);
  for (SonarRange& r : old.readings)
    r.age_s = 0.3;  // fired at 0.3 s, while the robot was still driving
  watch.update(old, at(0.2));
  EXPECT_EQ(watch.readings(3), 0);
}

TEST(MotionWatch, BeyondTheWatchedRangeAFarWallThatEchoesNowAndThenDoesNotMove) {
  MotionWatch watch;
  std::array<double, 8> far = kRoom;
  far[3] = 4.2;
  watch.update(scan_at(0, far), at(0));
  far[3] = 5.0;  // no echo this time
  watch.update(scan_at(0.32, far), at(0));
  EXPECT_EQ(watch.motions(), 0);
  EXPECT_FALSE(watch.occluded(3));
}

}  // namespace
}  // namespace pmesh::fuzzy
