// The whole frame: composition at several sizes, graceful truncation, keys and the help overlay.
#include <gtest/gtest.h>

#include "dashboard/canvas.h"
#include "dashboard/dashboard.h"
#include "dashboard/layout.h"
#include "dashboard/text_screen.h"
#include "sample_builders.h"

namespace pmesh::dashboard {
namespace {

using testing::kSecond;
constexpr int64_t kT0 = 1'700'000'000 * kSecond;
TopicHealthRow row_of(const RobotView& v, MeshTopic t) {
  return v.health[static_cast<std::size_t>(t)];
}
constexpr std::array<float, 8> kRanges{0.40f, 0.90f, 1.20f, 1.50f, 2.50f, 3.00f, 0.70f, 0.25f};

// A model that has heard everything about `robot` at kT0.
void feed_everything(MeshModel& model, const std::string& robot, int64_t t = kT0) {
  testing::SonarSample scan(robot, kRanges, 1, t);
  model.on_sample(scan.scan, t);
  model.on_sample(testing::stereo_obstacle(robot, 1.87f, 1, t), t);
  model.on_sample(testing::controller_trace(robot, ControllerMode::Normal, 1, t), t);
  model.on_sample(testing::wheel_command(robot, 0.35f, 0.30f, 1, t), t);
  model.on_sample(testing::robot_state(robot, 0.33f, 0.29f, 1, t), t);
  for (const char* s :
       {"pioneer-sim", "sip-bridge", "stereo-depth", "fuzzy-controller", "pioneer-dashboard"}) {
    model.on_sample(testing::service_status(robot, s, ServiceState::Running, 1, t), t);
  }
}

// Draws a frame of rows x cols inside a larger screen and checks nothing landed outside it.
TextScreen frame_in_a_box(const MeshModel& model, const std::string& robot, int rows, int cols,
                          std::vector<std::string>* hidden = nullptr) {
  TextScreen outer(rows + 4, cols + 8);
  outer.clear();
  Canvas inner(outer, 2, 4, rows, cols);
  Layout layout;
  const auto h = layout.draw(inner, model.view(robot, kT0),
                             FrameInfo{.robot_index = 0, .robot_count = 1, .domain = 3});
  if (hidden) *hidden = h;
  for (int r = 0; r < outer.rows(); ++r) {
    const std::string line = outer.line(r);
    for (int c = 0; c < outer.cols(); ++c) {
      const bool inside = r >= 2 && r < 2 + rows && c >= 4 && c < 4 + cols;
      if (!inside) {
        EXPECT_EQ(line[static_cast<std::size_t>(c)], ' ') << "drawn outside at " << r << "," << c;
      }
    }
  }
  TextScreen exact(rows, cols);
  layout.draw(exact, model.view(robot, kT0),
              FrameInfo{.robot_index = 0, .robot_count = 1, .domain = 3});
  return exact;
}

TEST(Layout, At80x24EverythingImportantFitsAndTheRestIsNamedAsHidden) {
  MeshModel model;
  feed_everything(model, "pioneer");
  std::vector<std::string> hidden;
  const TextScreen screen = frame_in_a_box(model, "pioneer", 24, 80, &hidden);
  SCOPED_TRACE(screen.text());
  EXPECT_TRUE(screen.contains("pioneer-dashboard | robot pioneer (1/1) | domain 3"));
  for (const char* panel :
       {"Sonar ring", "Controller", "Wheels", "Topic health", "Pose & link", "Services"}) {
    EXPECT_TRUE(screen.contains(panel)) << panel;
  }
  EXPECT_TRUE(screen.contains("0.25"));
  EXPECT_TRUE(screen.contains("NORMAL"));
  ASSERT_FALSE(hidden.empty());
  EXPECT_TRUE(screen.line(23).find("hidden:") != std::string::npos);
  EXPECT_TRUE(screen.line(23).find("80x24") != std::string::npos);
}

TEST(Layout, At100x30NothingIsHidden) {
  MeshModel model;
  feed_everything(model, "pioneer");
  std::vector<std::string> hidden;
  const TextScreen screen = frame_in_a_box(model, "pioneer", 30, 100, &hidden);
  EXPECT_TRUE(hidden.empty()) << screen.text();
  EXPECT_TRUE(screen.contains("History"));
  EXPECT_TRUE(screen.contains("pioneer-dashboard  alive"));
}

TEST(Layout, WideScreensUseThreeColumnsAndNarrowOnesOne) {
  MeshModel model;
  feed_everything(model, "pioneer");
  const TextScreen wide = frame_in_a_box(model, "pioneer", 40, 150);
  const auto ring = wide.find("Sonar ring");
  const auto health = wide.find("Topic health");
  EXPECT_EQ(ring.first, health.first) << wide.text();  // side by side at the top
  const TextScreen narrow = frame_in_a_box(model, "pioneer", 60, 60);
  EXPECT_LT(narrow.find("Controller").first, narrow.find("Sonar ring").first) << narrow.text();
}

TEST(Layout, TinyAndDegenerateScreensDoNotCrash) {
  MeshModel model;
  feed_everything(model, "pioneer");
  for (auto [rows, cols] :
       std::vector<std::pair<int, int>>{{1, 1}, {2, 10}, {5, 20}, {10, 40}, {24, 79}, {0, 0}}) {
    frame_in_a_box(model, "pioneer", rows, cols);
  }
}

TEST(Layout, ARobotNeverHeardFromShowsNoDataEverywhere) {
  MeshModel model;
  const TextScreen screen = frame_in_a_box(model, "ghost", 30, 100);
  EXPECT_TRUE(screen.contains("robot ghost"));
  EXPECT_TRUE(screen.contains("no data"));
  EXPECT_TRUE(screen.contains("no heartbeats for this robot"));
}

TEST(Dashboard, QuestionMarkShowsHelpAndAnyKeyClosesIt) {
  MeshModel model;
  feed_everything(model, "pioneer");
  Dashboard dashboard(model, "pioneer", 0);
  TextScreen screen(24, 80);
  EXPECT_EQ(dashboard.handle_key('?', kT0), Dashboard::KeyResult::Redraw);
  dashboard.render(screen, kT0);
  EXPECT_TRUE(screen.contains("Help")) << screen.text();
  EXPECT_TRUE(screen.contains("q        quit"));
  EXPECT_TRUE(screen.contains("tab      next robot"));
  EXPECT_EQ(dashboard.handle_key('x', kT0), Dashboard::KeyResult::Redraw);
  dashboard.render(screen, kT0);
  EXPECT_FALSE(screen.contains("q        quit"));
}

TEST(Dashboard, TabCyclesThroughTheRobotsHeardFrom) {
  MeshModel model;
  feed_everything(model, "alpha");
  feed_everything(model, "beta");
  Dashboard dashboard(model, "pioneer", 0);  // asked for, never heard from: still a choice
  TextScreen screen(24, 80);
  dashboard.render(screen, kT0);
  EXPECT_TRUE(screen.contains("robot pioneer (3/3)")) << screen.text();
  dashboard.handle_key('\t', kT0);
  dashboard.render(screen, kT0);
  EXPECT_TRUE(screen.contains("robot alpha (1/3)")) << screen.text();
  dashboard.handle_key('\t', kT0);
  EXPECT_EQ(dashboard.robot(), "beta");
  dashboard.handle_key('\t', kT0);
  EXPECT_EQ(dashboard.robot(), "pioneer");
}

TEST(Dashboard, PauseFreezesTheFrameUntilResumed) {
  MeshModel model;
  feed_everything(model, "pioneer");
  Dashboard dashboard(model, "pioneer", 0);
  dashboard.handle_key('p', kT0);
  model.on_sample(testing::stereo_obstacle("pioneer", 0.55f, 2, kT0 + kSecond), kT0 + kSecond);
  TextScreen screen(30, 100);
  dashboard.render(screen, kT0 + 10 * kSecond);
  EXPECT_TRUE(screen.contains("PAUSED")) << screen.text();
  EXPECT_TRUE(screen.contains("front 1.87 m"));
  EXPECT_FALSE(screen.contains("STALE"));  // frozen at the moment of pausing
  dashboard.handle_key('p', kT0 + kSecond);
  dashboard.render(screen, kT0 + kSecond);
  EXPECT_FALSE(screen.contains("PAUSED"));
  EXPECT_TRUE(screen.contains("front 0.55 m")) << screen.text();
}

TEST(Dashboard, ResetZeroesTheCountersShownAndQQuits) {
  MeshModel model;
  for (uint64_t seq : {1, 5})
    model.on_sample(testing::robot_state("pioneer", 0, 0, seq, kT0), kT0);
  Dashboard dashboard(model, "pioneer", 0);
  EXPECT_EQ(row_of(model.view("pioneer", kT0), MeshTopic::RobotState).lost, 3u);
  EXPECT_EQ(dashboard.handle_key('r', kT0), Dashboard::KeyResult::Redraw);
  EXPECT_EQ(row_of(model.view("pioneer", kT0), MeshTopic::RobotState).lost, 0u);
  EXPECT_EQ(dashboard.handle_key('z', kT0), Dashboard::KeyResult::Ignored);
  EXPECT_EQ(dashboard.handle_key('q', kT0), Dashboard::KeyResult::Quit);
}

}  // namespace
}  // namespace pmesh::dashboard
