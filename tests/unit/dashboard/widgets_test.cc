// Each widget drawn alone into a TextScreen shows the numbers it was given, with the right
// attributes, and marks stale data.
#include <gtest/gtest.h>

#include <algorithm>

#include "dashboard/canvas.h"
#include "dashboard/internal/format.h"
#include "dashboard/mesh_model.h"
#include "dashboard/text_screen.h"
#include "dashboard/widgets/controller_panel.h"
#include "dashboard/widgets/robot_panel.h"
#include "dashboard/widgets/services_panel.h"
#include "dashboard/widgets/sonar_numbers.h"
#include "dashboard/widgets/sonar_ring.h"
#include "dashboard/widgets/sparklines.h"
#include "dashboard/widgets/stereo_panel.h"
#include "dashboard/widgets/topic_health_table.h"
#include "dashboard/widgets/wheel_bars.h"
#include "sample_builders.h"

namespace pmesh::dashboard {
namespace {

using testing::kSecond;
constexpr int64_t kT0 = 1'700'000'000 * kSecond;
constexpr std::array<float, 8> kRanges{0.40f, 0.90f, 1.20f, 1.50f, 2.50f, 3.00f, 0.70f, 0.25f};

TextScreen draw(const Widget& widget, const RobotView& view, int rows, int cols) {
  TextScreen screen(rows, cols);
  Canvas canvas(screen, 0, 0, rows, cols);
  widget.draw(canvas, view);
  return screen;
}

RobotView sonar_view(int64_t now) {
  MeshModel model;
  testing::SonarSample scan("ring", kRanges, 1, kT0);
  model.on_sample(scan.scan, kT0);
  return model.view("ring", now);
}

int count(const std::string& s, char c) {
  return static_cast<int>(std::count(s.begin(), s.end(), c));
}

TEST(SonarRing, ShowsEveryRangeAroundTheRobotWithNearerMoreAlarming) {
  const TextScreen screen = draw(SonarRing(), sonar_view(kT0), 10, 40);
  SCOPED_TRACE(screen.text());
  for (const char* r : {"0.40", "0.90", "1.20", "1.50", "2.50", "3.00", "0.70", "0.25"}) {
    EXPECT_TRUE(screen.contains(r)) << r;
  }
  // Left side beam left of the robot, right side beam right of it, front beams above it.
  const auto robot = screen.find("P3-AT");
  ASSERT_GE(robot.first, 0);
  EXPECT_LT(screen.find("0.40").second, robot.second);
  EXPECT_GT(screen.find("0.25").second, robot.second);
  EXPECT_LT(screen.find("1.50").first, robot.first);
  EXPECT_LT(screen.find("2.50").first, robot.first);
  // 0.25 m is an alarm, 0.40 m a warning, 0.70 m a notice, 3 m fine.
  const auto at = [&](const char* text) {
    const auto p = screen.find(text);
    return screen.attr_at(p.first, p.second);
  };
  EXPECT_EQ(at("0.25"), Attr::Alarm);
  EXPECT_EQ(at("0.40"), Attr::Warn);
  EXPECT_EQ(at("0.70"), Attr::Notice);
  EXPECT_EQ(at("3.00"), Attr::Good);
  EXPECT_TRUE(screen.contains("nearest 0.25 m (beam 7)"));
  EXPECT_FALSE(screen.contains("STALE"));
}

TEST(SonarRing, DrawsTheRearRingBelowTheRobotWhenThereIsRoom) {
  MeshModel model;
  constexpr std::array<float, 8> kRear{1.11f, 1.22f, 1.33f, 0.19f, 1.55f, 1.66f, 1.77f, 1.88f};
  testing::SonarSample scan("ring", kRanges, kRear, 1, kT0);
  model.on_sample(scan.scan, kT0);
  const RobotView view = model.view("ring", kT0);
  EXPECT_EQ(SonarRing().preferred_rows(view, 40), 15);
  const TextScreen screen = draw(SonarRing(), view, 15, 40);
  SCOPED_TRACE(screen.text());
  const auto robot = screen.find("P3-AT");
  ASSERT_GE(robot.first, 0);
  for (const char* r : {"1.11", "1.22", "1.33", "0.19", "1.55", "1.66", "1.77", "1.88", "0.40"}) {
    EXPECT_TRUE(screen.contains(r)) << r;
  }
  // Sonars 11 and 12 look straight back: below the robot; 8 is right of it, 15 left of it.
  EXPECT_GT(screen.find("0.19").first, robot.first);
  EXPECT_GT(screen.find("1.55").first, robot.first);
  EXPECT_GT(screen.find("1.11").second, robot.second);
  EXPECT_LT(screen.find("1.88").second, robot.second);
  EXPECT_TRUE(screen.contains("nearest 0.19 m (beam 11)"));
  // Without the room, the front ring as before.
  const TextScreen small = draw(SonarRing(), view, 10, 40);
  EXPECT_FALSE(small.contains("1.55")) << small.text();
  EXPECT_TRUE(small.contains("0.40"));
}

TEST(SonarRing, MarksAStaleScanStaleAndDim) {
  const TextScreen screen = draw(SonarRing(), sonar_view(kT0 + 5 * kSecond / 2), 10, 40);
  EXPECT_TRUE(screen.contains("STALE 2.5s")) << screen.text();
  const auto p = screen.find("0.25");
  EXPECT_EQ(screen.attr_at(p.first, p.second), Attr::Dim);
}

TEST(SonarRing, SaysNoDataWhenNothingCame) {
  const TextScreen screen = draw(SonarRing(), RobotView{}, 10, 40);
  EXPECT_TRUE(screen.contains("no data"));
  EXPECT_TRUE(screen.contains("P3-AT"));
}

TEST(SonarNumbers, ListsEachTransducerByIndex) {
  const TextScreen screen = draw(SonarNumbers(), sonar_view(kT0), 3, 40);
  EXPECT_TRUE(screen.contains("0 0.40")) << screen.text();
  EXPECT_TRUE(screen.contains("7 0.25"));
}

TEST(Bar, LengthIsProportionalToSpeedOnTheSideOfItsSign) {
  // 21 cells: half-width 10, one cell per 0.07 m/s at 0.7 full scale.
  EXPECT_EQ(internal::bar(0.35f, 0.7f, 21), "          |#####     ");
  EXPECT_EQ(internal::bar(-0.14f, 0.7f, 21), "        ##|          ");
  EXPECT_EQ(internal::bar(0.0f, 0.7f, 21), "          |          ");
  EXPECT_EQ(internal::bar(0.7f, 0.7f, 21), "          |##########");
  EXPECT_EQ(internal::bar(1.4f, 0.7f, 21), "          |#########>");
  // An even width is made odd: 20 cells draw as 19.
  EXPECT_EQ(internal::bar(-2.0f, 0.7f, 20), "<########|         ");
}

TEST(WheelBars, DrawsCommandedAndMeasuredSpeedsAsBarsOfTheRightLength) {
  MeshModel model;
  model.on_sample(testing::wheel_command("w", 0.35f, -0.70f, 1, kT0), kT0);
  model.on_sample(testing::robot_state("w", 0.175f, 0.0f, 1, kT0), kT0);
  // 40 columns: the bar gets 40 - 14 = 26 cells, made odd: 25, half-width 12.
  const TextScreen screen = draw(WheelBars(), model.view("w", kT0), 5, 40);
  SCOPED_TRACE(screen.text());
  const std::string l_cmd = screen.line(1);
  const std::string l_meas = screen.line(2);
  const std::string r_cmd = screen.line(3);
  const std::string r_meas = screen.line(4);
  EXPECT_EQ(l_cmd.substr(0, 5), "L cmd");
  EXPECT_EQ(count(l_cmd, '#'), 6);  // 0.35 / 0.7 * 12
  EXPECT_GT(l_cmd.find('#'), l_cmd.find('|'));
  EXPECT_NE(l_cmd.find("+0.35"), std::string::npos);
  EXPECT_EQ(count(l_meas, '#'), 3);  // 0.175 / 0.7 * 12
  EXPECT_EQ(count(r_cmd, '#'), 12);  // full scale, backwards
  EXPECT_LT(r_cmd.find('#'), r_cmd.find('|'));
  EXPECT_NE(r_cmd.find("-0.70"), std::string::npos);
  EXPECT_EQ(count(r_meas, '#'), 0);
  EXPECT_FALSE(screen.contains("STALE"));
}

TEST(WheelBars, MarksStaleCommandsStale) {
  MeshModel model;
  model.on_sample(testing::wheel_command("w", 0.35f, 0.35f, 1, kT0), kT0);
  const TextScreen screen = draw(WheelBars(), model.view("w", kT0 + 2 * kSecond), 5, 40);
  EXPECT_TRUE(screen.contains("STALE")) << screen.text();
  EXPECT_EQ(screen.attr_at(1, screen.line(1).find('#')), Attr::Dim);
}

TEST(ControllerPanel, ShowsModeAndTheThreeInputsWithTheirSources) {
  MeshModel model;
  model.on_sample(testing::controller_trace("c", ControllerMode::Degraded, 1, kT0), kT0);
  const TextScreen screen = draw(ControllerPanel(), model.view("c", kT0), 6, 44);
  SCOPED_TRACE(screen.text());
  const auto mode = screen.find("DEGRADED");
  ASSERT_GE(mode.first, 0);
  EXPECT_EQ(screen.attr_at(mode.first, mode.second), Attr::Warn);
  EXPECT_NE(screen.line(2).find("0.84 m  sonar"), std::string::npos);
  EXPECT_NE(screen.line(3).find("1.62 m  sonar"), std::string::npos);
  EXPECT_NE(screen.line(4).find("2.37 m  stereo"), std::string::npos);
  EXPECT_TRUE(screen.contains("front from the forward sonars"));
}

TEST(StereoPanel, ShowsFrontDistanceAndAgeAndGoesStale) {
  MeshModel model;
  model.on_sample(testing::stereo_obstacle("s", 1.87f, 1, kT0), kT0);
  const TextScreen fresh = draw(StereoPanel(), model.view("s", kT0 + kSecond / 4), 2, 60);
  EXPECT_TRUE(fresh.contains("front 1.87 m")) << fresh.text();
  EXPECT_TRUE(fresh.contains("age 0.25s"));
  EXPECT_TRUE(fresh.contains("match 120/300"));
  const TextScreen stale = draw(StereoPanel(), model.view("s", kT0 + 3 * kSecond), 2, 40);
  EXPECT_TRUE(stale.contains("STALE 3.0s")) << stale.text();
}

TEST(StereoPanel, ShowsTheTrueFrontDistanceBesideTheMeasuredOne) {
  MeshModel model;
  model.on_sample(testing::stereo_obstacle("s", 1.87f, 1, kT0), kT0);
  SimTruthSample truth;
  truth.robot = "s";
  truth.seq = 1;
  truth.stamp_ns = kT0;
  truth.front_obstacle = true;
  truth.front_distance_m = 1.80f;
  model.on_sample(truth, kT0);
  const RobotView view = model.view("s", kT0);
  EXPECT_EQ(StereoPanel().preferred_rows(view, 60), 3);
  const TextScreen screen = draw(StereoPanel(), view, 3, 60);
  EXPECT_TRUE(screen.contains("true  1.80 m")) << screen.text();
  EXPECT_TRUE(screen.contains("error +0.07 m")) << screen.text();
  // Without the simulator there is no truth, and the panel keeps its two rows.
  MeshModel real;
  real.on_sample(testing::stereo_obstacle("s", 1.87f, 1, kT0), kT0);
  EXPECT_EQ(StereoPanel().preferred_rows(real.view("s", kT0), 60), 2);
}

TEST(RobotPanel, ShowsOdometryAndLink) {
  MeshModel model;
  model.on_sample(testing::robot_state("p", 0.1f, 0.1f, 1, kT0), kT0);
  const TextScreen screen = draw(RobotPanel(), model.view("p", kT0), 5, 44);
  SCOPED_TRACE(screen.text());
  EXPECT_TRUE(screen.contains("x   1.25 y  -0.50"));
  const auto link = screen.find("CONNECTED");
  ASSERT_GE(link.first, 0);
  EXPECT_EQ(screen.attr_at(link.first, link.second), Attr::Good);
  EXPECT_TRUE(screen.contains("sips 321"));
  // A bridge that went quiet: the link can no longer be trusted.
  const TextScreen quiet = draw(RobotPanel(), model.view("p", kT0 + 5 * kSecond), 5, 44);
  EXPECT_TRUE(quiet.contains("LOST?")) << quiet.text();
  EXPECT_TRUE(quiet.contains("STALE"));
}

TEST(ServicesPanel, ShowsAliveAndGoneServices) {
  MeshModel model;
  model.on_sample(testing::service_status("s", "sip-bridge", ServiceState::Running, 1, kT0), kT0);
  model.on_sample(
      testing::service_status("s", "stereo-depth", ServiceState::Running, 1, kT0 - 4 * kSecond),
      kT0);
  model.on_sample(testing::service_status("s", "fuzzy-controller", ServiceState::Stopped, 1, kT0),
                  kT0);
  const TextScreen screen = draw(ServicesPanel(), model.view("s", kT0), 4, 60);
  SCOPED_TRACE(screen.text());
  EXPECT_TRUE(screen.contains("1/3 alive"));
  const auto row_of = [&](const char* name) { return screen.find(name).first; };
  EXPECT_NE(screen.line(row_of("sip-bridge")).find("alive"), std::string::npos);
  EXPECT_NE(screen.line(row_of("stereo-depth")).find("GONE"), std::string::npos);
  EXPECT_NE(screen.line(row_of("fuzzy-controller")).find("GONE"), std::string::npos);
  EXPECT_NE(screen.line(row_of("fuzzy-controller")).find("STOPPED"), std::string::npos);
  // Too little room for a row each: a compact list, GONE still marked.
  const TextScreen small = draw(ServicesPanel(), model.view("s", kT0), 2, 40);
  SCOPED_TRACE(small.text());
  EXPECT_EQ(small.line(1), "fuzzy-controller GONE  +2 more          ");
  const TextScreen three = draw(ServicesPanel(), model.view("s", kT0), 3, 40);
  SCOPED_TRACE(three.text());
  EXPECT_EQ(three.line(1), "fuzzy-controller GONE  sip-bridge ok    ");
  EXPECT_EQ(three.line(2), "stereo-depth GONE                       ");
}

TEST(TopicHealthTable, ShowsRateAgeLostAndDeadlineMisses) {
  MeshModel model;
  for (uint64_t seq = 1; seq <= 50; ++seq) {
    if (seq % 10 == 0) continue;  // gaps of one at 10, 20, 30, 40; 49 is the last sample
    const int64_t t = kT0 + static_cast<int64_t>(seq) * kSecond / 10;
    model.on_sample(testing::robot_state("h", 0, 0, seq, t), t);
  }
  model.on_reader_counters(MeshTopic::RobotState, {.matched_writers = 2, .deadline_missed = 3});
  const TextScreen screen = draw(TopicHealthTable(), model.view("h", kT0 + 5 * kSecond), 9, 40);
  SCOPED_TRACE(screen.text());
  const std::string row = screen.line(screen.find("RobotState").first);
  // 45 samples over the 4.9 s since the first, 0.1 s old, 4 lost, 3 deadline misses, 2 writers.
  EXPECT_EQ(row.substr(15), "  9.2  0.1s    4   3  2  ");
  const std::string sonar = screen.line(screen.find("SonarScan").first);
  EXPECT_NE(sonar.find('-'), std::string::npos);
}

TEST(Sparklines, ShowTheLatestValueAndOneCharacterPerPoint) {
  MeshModel model;
  for (int i = 0; i < 8; ++i) {
    const int64_t t = kT0 + i * kSecond / 4;
    auto trace =
        testing::controller_trace("k", ControllerMode::Normal, static_cast<uint64_t>(i + 1), t);
    trace.front_m = i < 4 ? 0.0f : 2.0f;
    model.on_sample(trace, t);
  }
  const TextScreen screen = draw(Sparklines(), model.view("k", kT0 + 2 * kSecond), 5, 40);
  SCOPED_TRACE(screen.text());
  EXPECT_NE(screen.line(1).find("+2.00m   ____####"), std::string::npos);
  EXPECT_NE(screen.line(2).find("--"), std::string::npos);
}

}  // namespace
}  // namespace pmesh::dashboard
