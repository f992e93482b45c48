// match_to_map (--map-localize): readings drawn from a pose the odometry has let drift fit the
// map best at the offset back to the truth, and the correction is that offset times the gain;
// readings from the true pose, or of nothing the map holds, correct nothing.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>
#include <vector>

#include "services/fuzzy_controller/map_matcher.h"
#include "services/fuzzy_controller/route_guide.h"
#include "test_scans.h"

namespace pmesh::fuzzy {
namespace {

using testing::kNow;

struct Segment {
  double x0, y0, x1, y1;
};

// The end of a corridor, each wall along the middle of a row of the map's cells (the map holds a
// surface somewhere in a cell; the matcher takes its middle).
const std::array<Segment, 3> kWalls = {
    {{2.05, -3.0, 2.05, 3.0}, {-3.0, 1.25, 3.0, 1.25}, {-3.0, -1.05, 3.0, -1.05}}};

// The nearest wall along a ray, or infinity.
double cast(double x, double y, double a) {
  const double dx = std::cos(a), dy = std::sin(a);
  double best = INFINITY;
  for (const Segment& s : kWalls) {
    const double ex = s.x1 - s.x0, ey = s.y1 - s.y0;
    const double den = dx * ey - dy * ex;
    if (std::abs(den) < 1e-12) continue;
    const double t = ((s.x0 - x) * ey - (s.y0 - y) * ex) / den;
    const double u = ((s.x0 - x) * dy - (s.y0 - y) * dx) / den;
    if (t > 0 && u >= 0 && u <= 1) best = std::min(best, t);
  }
  return best;
}

// The map the robot drew earlier: the walls' cells.
SonarMap walls_map() {
  SonarMap m;
  for (const Segment& s : kWalls) {
    const double len = std::hypot(s.x1 - s.x0, s.y1 - s.y0);
    for (double t = 0; t <= len; t += m.cell_m() / 2) {
      int ix, iy;
      if (m.cell_of(s.x0 + (s.x1 - s.x0) * t / len, s.y0 + (s.y1 - s.y0) * t / len, ix, iy))
        m.set_log_odds(ix, iy, 3);
    }
  }
  return m;
}

// The sixteen sonars' readings from the true pose (7 rays a cone, the nearest echo, as the
// simulator does), each drawn from the pose the odometry believes: the truth plus `drift`.
std::vector<MapReading> readings(double truth_x, double truth_y, double drift_x, double drift_y) {
  std::vector<MapReading> out;
  const double half_beam = 15 * M_PI / 180;
  for (const auto& p : testing::kPose) {
    const double heading = p[2] * M_PI / 180;
    double range = INFINITY;
    for (int k = -3; k <= 3; ++k)
      range = std::min(range, cast(truth_x + p[0], truth_y + p[1], heading + half_beam * k / 3));
    const bool echo = range < 5.0;
    out.push_back({truth_x + drift_x + p[0], truth_y + drift_y + p[1], heading, half_beam,
                   echo ? range : 5.0, echo});
  }
  return out;
}

// The robot faces +x: sideways is y. By default only the sideways drift is corrected; with
// forward offsets tried too, both are.
TEST(MapMatcher, ReadingsFromADriftedPoseFitBestAtTheWayBack) {
  const SonarMap map = walls_map();
  for (const bool sideways_only : {true, false}) {
    MapMatchConfig config;
    config.sideways_only = sideways_only;
    // The odometry puts the robot this far off the truth (x ahead, y left).
    for (const auto& [drift_x, drift_y] : {std::pair{0.06, 0.06}, {-0.09, 0.03}, {0.03, -0.09}}) {
      SCOPED_TRACE(::testing::Message() << "drift " << drift_x << ", " << drift_y
                                        << (sideways_only ? ", sideways only" : ""));
      const MatchResult m = match_to_map(map, readings(0.5, 0.1, drift_x, drift_y),
                                         {0, 0.5 + drift_x, 0.1 + drift_y, 0}, config);
      ASSERT_TRUE(m.matched) << m.score_none << " " << m.score_best;
      EXPECT_EQ(m.readings, 16);
      EXPECT_GE(m.score_best - m.score_none, config.min_advantage);
      EXPECT_NEAR(m.dx_m, sideways_only ? 0 : -config.gain * drift_x, 1e-9);
      EXPECT_NEAR(m.dy_m, -config.gain * drift_y, 1e-9);
      EXPECT_NEAR(m.dtheta_rad, 0, 1e-9);
    }
  }
}

// Sideways is the robot's own: for a robot said to face +y, a drift in y is along its way, and
// the offsets tried (in x) find nothing better.
TEST(MapMatcher, SidewaysIsTheRobotsOwnLeftAndRight) {
  const SonarMap map = walls_map();
  const auto drifted = readings(0.5, 0.1, 0.0, 0.06);
  EXPECT_TRUE(match_to_map(map, drifted, {0, 0.5, 0.16, 0}).matched);
  EXPECT_FALSE(match_to_map(map, drifted, {0, 0.5, 0.16, M_PI / 2}).matched);
}

TEST(MapMatcher, ReadingsFromTheTruePoseOrOfWhatTheMapLacksCorrectNothing) {
  const SonarMap map = walls_map();
  const MatchResult truth = match_to_map(map, readings(0.5, 0.1, 0, 0), {0, 0.5, 0.1, 0});
  EXPECT_FALSE(truth.matched) << truth.score_none << " " << truth.score_best;
  EXPECT_EQ(truth.dx_m, 0);
  EXPECT_EQ(truth.dy_m, 0);

  const SonarMap empty;  // nothing drawn: nothing to fit
  const MatchResult unseen =
      match_to_map(empty, readings(0.5, 0.1, 0.06, 0.06), {0, 0.56, 0.16, 0});
  EXPECT_FALSE(unseen.matched);
  EXPECT_EQ(unseen.score_none, 0);
  EXPECT_EQ(unseen.score_best, 0);

  // Too few readings to go on.
  std::vector<MapReading> few = readings(0.5, 0.1, 0.06, 0.06);
  few.resize(8);
  EXPECT_FALSE(match_to_map(map, few, {0, 0.56, 0.16, 0}).matched);
}

TEST(MapMatcher, AReadingSeeingFreeWhereTheMapHasAWallContradictsIt) {
  SonarMap map = walls_map();
  // A beam straight at the wall 1.55 m ahead reading 3 m: it saw free where the wall is drawn.
  const MapReading through{0.5, 0.0, 0.0, 15 * M_PI / 180, 3.0, true};
  const MapReading fits{0.5, 0.0, 0.0, 15 * M_PI / 180, 1.55, true};
  const MapReading short_of_it{0.5, 0.0, 0.0, 15 * M_PI / 180, 1.49, true};
  MapMatchConfig one;
  one.min_readings = 1;
  EXPECT_EQ(match_to_map(map, {through}, {0, 0.5, 0.0, 0}, one).score_none, -1);
  // Up to the march's 2 cm step off the wall's middle.
  EXPECT_NEAR(match_to_map(map, {fits}, {0, 0.5, 0.0, 0}, one).score_none, 1, 0.21);
  EXPECT_NEAR(match_to_map(map, {short_of_it}, {0, 0.5, 0.0, 0}, one).score_none, 0.4, 0.21);
}

TEST(MapMatcher, ACorrectionTurnsAboutTheGivenPointThenShifts) {
  const MapReading r{1.0, 0.0, 0.0, 0.2, 1.0, true};
  const MapReading c = corrected(r, 0.1, -0.2, M_PI / 2, 0.0, 0.0);
  EXPECT_NEAR(c.x_m, 0.1, 1e-12);
  EXPECT_NEAR(c.y_m, 0.8, 1e-12);
  EXPECT_NEAR(c.heading_rad, M_PI / 2, 1e-12);
  EXPECT_EQ(c.range_m, 1.0);
}

// The guide with --map-localize: the odometry says the robot stands 6 cm left of where it is;
// after a few replans against the map it has drawn before, the pose it plans from is back within
// a step of the truth, and the readings went into the map from the corrected pose.
TEST(RouteGuideLocalize, TheOdometrysSidewaysDriftIsTakenOutOverAFewReplans) {
  RouteGuideConfig config;
  config.localize = MapMatchConfig{};
  RouteGuide guide(config);
  guide.map() = walls_map();
  const double truth_x = 0.5, truth_y = 0.1, drift_y = 0.06;
  const OdometrySnapshot odometry{kNow, truth_x, truth_y + drift_y, 0};
  for (int step = 0; step < 30; ++step) {
    const int64_t now = kNow + step * 100'000'000LL;
    SonarSnapshot scan;
    scan.stamp_ns = now;
    scan.beam_width_rad = 30 * M_PI / 180;
    for (const MapReading& r : readings(truth_x, truth_y, 0, 0)) {
      const int i = static_cast<int>(scan.readings.size());
      scan.readings.push_back({i, r.range_m, r.echo, 0.05, testing::kPose[i][0],
                               testing::kPose[i][1], testing::kPose[i][2] * M_PI / 180});
    }
    OdometrySnapshot pose = guide.to_map(odometry);
    pose.stamp_ns = now;
    guide.step(scan, pose, {1.5, 0.1}, now);
  }
  const OdometrySnapshot corrected_pose = guide.to_map(odometry);
  EXPECT_GT(guide.corrections(), 0);
  EXPECT_NEAR(corrected_pose.y_m, truth_y, 0.03);
  EXPECT_DOUBLE_EQ(corrected_pose.x_m, truth_x);  // sideways only
  EXPECT_DOUBLE_EQ(corrected_pose.theta_rad, 0);
}

}  // namespace
}  // namespace pmesh::fuzzy
