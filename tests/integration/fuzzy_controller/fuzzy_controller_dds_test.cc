// The fuzzy-controller process over real DDS: the test plays the bridge (SonarScan) and the
// stereo detector (StereoObstacle) and reads what the controller commands and traces.
#include <gtest/gtest.h>

#include <csignal>

#include <array>
#include <chrono>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "idl/runtime/idl_fields.h"
#include "idl/runtime/reader.h"
#include "idl/runtime/writer.h"
#include "tests/support/child_process.h"
#include "tests/support/test_environment.h"

namespace pmesh {
namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

struct Trace {
  uint64_t sonar_seq = 0;
  uint64_t stereo_seq = 0;
  pmesh_ControllerMode mode = pmesh_MODE_STOPPED;
  pmesh_InputSource front_source = pmesh_SOURCE_NONE;
  pmesh_InputSource left_source = pmesh_SOURCE_NONE;
  float front_m = 0, left_mps = 0, right_mps = 0;
  std::string reason;
  std::size_t rules = 0;
  std::size_t fired = 0;
};

// One controller process for one robot name, with the test's ends of its topics.
class ControllerFixture {
 public:
  explicit ControllerFixture(const std::string& robot, std::vector<std::string> extra = {})
      : participant_(testing::test_participant_config(robot)),
        sonar_(participant_),
        stereo_(participant_),
        commands_(participant_, {.qos = std::nullopt, .robot = robot}),
        traces_(participant_, {.qos = std::nullopt, .robot = robot}),
        process_(args(robot, std::move(extra))) {
    EXPECT_TRUE(sonar_.wait_for_readers(1, 20s)) << process_.stderr_text();
    EXPECT_TRUE(commands_.wait_for_writers(1, 20s)) << process_.stderr_text();
  }

  // A scan stamped now with the eight front sonars at `ranges` (5 = no echo), readings `age_s` old.
  void publish_scan(std::array<float, 8> ranges, float age_s = 0.05f) {
    std::array<pmesh_SonarReading, 8> readings{};
    for (int i = 0; i < 8; ++i) {
      readings[i].index = static_cast<uint8_t>(i);
      readings[i].echo = ranges[i] < 5.0f;
      readings[i].range_m = readings[i].echo ? ranges[i] : 5.0f;
      readings[i].age_s = age_s;
    }
    pmesh_SonarScan scan{};
    scan.min_range_m = 0.15f;
    scan.max_range_m = 5.0f;
    scan.beam_width_rad = 0.52f;
    borrow_into(scan.readings, std::span<pmesh_SonarReading>(readings));
    sonar_.write(scan);
  }

  void publish_stereo(float distance) {
    pmesh_StereoObstacle o{};
    o.obstacle = true;
    o.front_distance_m = distance;
    stereo_.write(o);
  }

  // Publishes `scan` at 10 Hz until a trace satisfies `done` (returns it) or the timeout passes.
  std::optional<Trace> drive_until(const std::function<void()>& scan,
                                   const std::function<bool(const Trace&)>& done,
                                   std::chrono::seconds timeout = 15s) {
    const auto until = Clock::now() + timeout;
    while (Clock::now() < until) {
      scan();
      std::optional<Trace> hit;
      const auto next = Clock::now() + 100ms;
      while (!hit && Clock::now() < next) {
        for (const Trace& t : take_traces(20ms))
          if (done(t)) hit = t;
      }
      if (hit) return hit;
    }
    return std::nullopt;
  }

  std::vector<Trace> take_traces(std::chrono::milliseconds timeout) {
    std::vector<Trace> out;
    traces_.take_each(
        [&](const pmesh_ControllerTrace& s, const dds_sample_info_t&) {
          Trace t;
          t.sonar_seq = s.sonar_seq;
          t.stereo_seq = s.stereo_seq;
          t.mode = s.mode;
          t.front_source = s.front_source;
          t.left_source = s.left_front_source;
          t.front_m = s.front_m;
          t.left_mps = s.left_mps;
          t.right_mps = s.right_mps;
          t.reason = std::string(text_of(s.reason));
          t.rules = s.rules._length;
          for (const auto& r : elements_of(s.rules))
            if (r.degree > 0) ++t.fired;
          out.push_back(t);
        },
        timeout);
    return out;
  }

  // Every WheelCommand received within `timeout`, as (left, right).
  std::vector<std::pair<float, float>> take_commands(std::chrono::milliseconds timeout) {
    std::vector<std::pair<float, float>> out;
    commands_.take_each(
        [&](const pmesh_WheelCommand& c, const dds_sample_info_t&) {
          out.emplace_back(c.left_mps, c.right_mps);
        },
        timeout);
    return out;
  }

  testing::ChildProcess& process() { return process_; }

 private:
  static std::vector<std::string> args(const std::string& robot, std::vector<std::string> extra) {
    std::vector<std::string> a{testing::program("fuzzy-controller"), "--domain",
                               std::to_string(testing::test_domain()), "--robot", robot};
    a.insert(a.end(), extra.begin(), extra.end());
    return a;
  }

  Participant participant_;
  Writer<pmesh_SonarScan> sonar_;
  Writer<pmesh_StereoObstacle> stereo_;
  Reader<pmesh_WheelCommand> commands_;
  Reader<pmesh_ControllerTrace> traces_;
  testing::ChildProcess process_;
};

constexpr std::array<float, 8> kClear{5, 5, 5, 5, 5, 5, 5, 5};

TEST(FuzzyControllerDds, ClearSonarCruisesStraightAndTracesEverything) {
  ControllerFixture f("fc-clear");
  const auto t = f.drive_until([&] { f.publish_scan(kClear); },
                               [](const Trace& x) { return x.sonar_seq > 0; });
  ASSERT_TRUE(t) << f.process().stderr_text();
  EXPECT_EQ(t->mode, pmesh_MODE_DEGRADED) << t->reason;
  EXPECT_EQ(t->front_source, pmesh_SOURCE_SONAR);
  EXPECT_EQ(t->left_source, pmesh_SOURCE_SONAR);
  EXPECT_NEAR(t->left_mps, 0.35, 0.001);
  EXPECT_NEAR(t->right_mps, 0.35, 0.001);
  EXPECT_EQ(t->rules, 27u);
  EXPECT_EQ(t->fired, 1u);
  // The command says the same as the trace.
  std::optional<std::pair<float, float>> last;
  for (int i = 0; i < 20 && !(last && last->first > 0.3f); ++i) {
    f.publish_scan(kClear);
    for (const auto& c : f.take_commands(100ms))
      last = c;
  }
  ASSERT_TRUE(last);
  EXPECT_NEAR(last->first, 0.35, 0.001);
  EXPECT_NEAR(last->second, 0.35, 0.001);
}

TEST(FuzzyControllerDds, FreshStereoFeedsTheFrontInNormalMode) {
  ControllerFixture f("fc-stereo");
  const auto t = f.drive_until(
      [&] {
        f.publish_stereo(0.9f);
        f.publish_scan(kClear);
      },
      [](const Trace& x) { return x.front_source == pmesh_SOURCE_STEREO; });
  ASSERT_TRUE(t) << f.process().stderr_text();
  EXPECT_EQ(t->mode, pmesh_MODE_NORMAL) << t->reason;
  EXPECT_NEAR(t->front_m, 0.9, 1e-6);
  EXPECT_GT(t->stereo_seq, 0u);
  EXPECT_LT(t->left_mps + t->right_mps, 0.6f);  // slowing down for the obstacle
}

TEST(FuzzyControllerDds, StaleReadingsStopTheRobot) {
  ControllerFixture f("fc-stale");
  const auto t = f.drive_until([&] { f.publish_scan(kClear, 5.0f); },
                               [](const Trace& x) { return x.sonar_seq > 0; });
  ASSERT_TRUE(t) << f.process().stderr_text();
  EXPECT_EQ(t->mode, pmesh_MODE_STOPPED);
  EXPECT_EQ(t->left_mps, 0.0f);
  EXPECT_EQ(t->right_mps, 0.0f);
  EXPECT_NE(t->reason.find("all inputs stale"), std::string::npos) << t->reason;
}

TEST(FuzzyControllerDds, InvalidRangesStopTheRobotAndSayWhich) {
  ControllerFixture f("fc-nan");
  const auto t = f.drive_until(
      [&] {
        f.publish_scan({5, 5, 5, 5, -1.0f, 5, 5, 5});
      },
      [](const Trace& x) { return x.sonar_seq > 0; });
  ASSERT_TRUE(t) << f.process().stderr_text();
  EXPECT_EQ(t->mode, pmesh_MODE_STOPPED);
  EXPECT_EQ(t->left_mps, 0.0f);
  EXPECT_NE(t->reason.find("sonar 4"), std::string::npos) << t->reason;
}

TEST(FuzzyControllerDds, NoScansForAWhileStopsTheRobot) {
  ControllerFixture f("fc-silent");
  // First driving...
  ASSERT_TRUE(f.drive_until([&] { f.publish_scan(kClear); },
                            [](const Trace& x) { return x.left_mps > 0.3f; }))
      << f.process().stderr_text();
  // ...then the bridge goes quiet.
  std::optional<Trace> stop;
  const auto until = Clock::now() + 10s;
  while (!stop && Clock::now() < until) {
    for (const Trace& t : f.take_traces(100ms))
      if (t.reason.find("no SonarScan") != std::string::npos) stop = t;
  }
  ASSERT_TRUE(stop);
  EXPECT_EQ(stop->mode, pmesh_MODE_STOPPED);
  EXPECT_EQ(stop->left_mps, 0.0f);
  EXPECT_EQ(stop->right_mps, 0.0f);
}

TEST(FuzzyControllerDds, EmergencyStopOverridesTheRules) {
  ControllerFixture f("fc-emergency");
  const auto t = f.drive_until(
      [&] {
        f.publish_scan({5, 5, 5, 0.2f, 5, 5, 5, 5});
      },
      [](const Trace& x) { return x.sonar_seq > 0; });
  ASSERT_TRUE(t) << f.process().stderr_text();
  EXPECT_EQ(t->mode, pmesh_MODE_EMERGENCY);
  EXPECT_EQ(t->left_mps, 0.0f);
  EXPECT_EQ(t->right_mps, 0.0f);
  EXPECT_NE(t->reason.find("sonar 3"), std::string::npos) << t->reason;
}

TEST(FuzzyControllerDds, LastCommandAfterSigtermIsAStop) {
  ControllerFixture f("fc-sigterm");
  ASSERT_TRUE(f.drive_until([&] { f.publish_scan(kClear); },
                            [](const Trace& x) { return x.left_mps > 0.3f; }))
      << f.process().stderr_text();
  std::optional<std::pair<float, float>> last;
  for (const auto& c : f.take_commands(50ms))
    last = c;
  // Keep the scans coming so the controller is driving when the signal arrives.
  f.publish_scan(kClear);
  f.process().signal(SIGTERM);
  const auto until = Clock::now() + 10s;
  std::optional<int> code;
  while (!code && Clock::now() < until) {
    f.publish_scan(kClear);
    for (const auto& c : f.take_commands(20ms))
      last = c;
    code = f.process().wait(10ms);
  }
  ASSERT_TRUE(code);
  EXPECT_EQ(*code, 0) << f.process().stderr_text();
  for (const auto& c : f.take_commands(300ms))
    last = c;
  ASSERT_TRUE(last);
  EXPECT_EQ(last->first, 0.0f);
  EXPECT_EQ(last->second, 0.0f);
}

TEST(FuzzyControllerDds, EvalPrintsOutputsAndFiredRulesWithoutDds) {
  const auto r =
      testing::run_program({testing::program("fuzzy-controller"), "--eval", "0.1", "3", "3"}, 30s);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("left_wheel +0.3500"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("right_wheel +0.1000"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("if front is far and left_front is near and right_front is far"),
            std::string::npos)
      << r.out;
}

TEST(FuzzyControllerDds, BrokenRuleBaseFailsWithTheFileName) {
  const std::string dir = testing::temp_dir("fc-broken");
  const std::string path = dir + "/broken.fll";
  FILE* out = std::fopen(path.c_str(), "w");
  ASSERT_TRUE(out);
  std::fputs("Engine: broken\nInputVariable: front\n  range: zero three\n", out);
  std::fclose(out);
  const auto r = testing::run_program(
      {testing::program("fuzzy-controller"), "--rules", path, "--eval", "1", "1", "1"}, 30s);
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find(path + ":3"), std::string::npos) << r.err;
  // The service refuses to start with it too, naming the file.
  const auto s = testing::run_program(
      {testing::program("fuzzy-controller"), "--domain", std::to_string(testing::test_domain()),
       "--robot", "fc-broken", "--rules", path},
      30s);
  EXPECT_NE(s.exit_code, 0);
  EXPECT_NE((s.out + s.err).find("broken.fll"), std::string::npos) << s.out << s.err;
}

TEST(FuzzyControllerDds, BoundarySettingsWithoutTheirModeAreRefused) {
  const std::string fc = testing::program("fuzzy-controller");
  const auto tuning =
      testing::run_program({fc, "--boundary-stall", "5", "--eval", "1", "1", "1"}, 30s);
  EXPECT_EQ(tuning.exit_code, 2);
  EXPECT_NE(tuning.err.find("need --boundary-follow"), std::string::npos) << tuning.err;
  const auto no_goal =
      testing::run_program({fc, "--boundary-follow", "--eval", "1", "1", "1"}, 30s);
  EXPECT_EQ(no_goal.exit_code, 2);
  EXPECT_NE(no_goal.err.find("needs --goal"), std::string::npos) << no_goal.err;
}

TEST(FuzzyControllerDds, RouteSettingsWithoutTheirModeAreRefused) {
  const std::string fc = testing::program("fuzzy-controller");
  const auto tuning =
      testing::run_program({fc, "--route-lookahead", "1", "--eval", "1", "1", "1"}, 30s);
  EXPECT_EQ(tuning.exit_code, 2);
  EXPECT_NE(tuning.err.find("need --plan-route"), std::string::npos) << tuning.err;
  const auto no_goal = testing::run_program({fc, "--plan-route", "--eval", "1", "1", "1"}, 30s);
  EXPECT_EQ(no_goal.exit_code, 2);
  EXPECT_NE(no_goal.err.find("needs --goal"), std::string::npos) << no_goal.err;
  const auto both =
      testing::run_program({fc, "--plan-route", "--boundary-follow", "--goal", "2,0"}, 30s);
  EXPECT_EQ(both.exit_code, 2);
  EXPECT_NE(both.err.find("exclude each other"), std::string::npos) << both.err;
  const auto follow_alone =
      testing::run_program({fc, "--follow-route", "--goal", "2,0", "--eval", "1", "1", "1"}, 30s);
  EXPECT_EQ(follow_alone.exit_code, 2);
  EXPECT_NE(follow_alone.err.find("--follow-route needs --plan-route"), std::string::npos)
      << follow_alone.err;
  const auto follow_tuning = testing::run_program(
      {fc, "--follow-cruise", "0.2", "--goal", "2,0", "--plan-route", "--eval", "1", "1", "1"},
      30s);
  EXPECT_EQ(follow_tuning.exit_code, 2);
  EXPECT_NE(follow_tuning.err.find("need --follow-route"), std::string::npos) << follow_tuning.err;
  const auto inverted = testing::run_program(
      {fc, "--goal", "2,0", "--plan-route", "--follow-route", "--follow-hand-back", "10",
       "--follow-max-hand-back", "5", "--eval", "1", "1", "1"},
      30s);
  EXPECT_EQ(inverted.exit_code, 2);
  EXPECT_NE(inverted.err.find("--follow-max-hand-back 5 is below --follow-hand-back 10"),
            std::string::npos)
      << inverted.err;
  const auto localize_alone =
      testing::run_program({fc, "--map-localize", "--goal", "2,0", "--eval", "1", "1", "1"}, 30s);
  EXPECT_EQ(localize_alone.exit_code, 2);
  EXPECT_NE(localize_alone.err.find("--map-localize needs --plan-route"), std::string::npos)
      << localize_alone.err;
  const auto dump_alone = testing::run_program(
      {fc, "--map-dump", "/tmp", "--goal", "2,0", "--eval", "1", "1", "1"}, 30s);
  EXPECT_EQ(dump_alone.exit_code, 2);
  EXPECT_NE(dump_alone.err.find("need --plan-route"), std::string::npos) << dump_alone.err;
  const auto dump_nowhere =
      testing::run_program({fc, "--map-dump", "/nonexistent-map-dir", "--goal", "2,0",
                            "--plan-route", "--eval", "1", "1", "1"},
                           30s);
  EXPECT_NE(dump_nowhere.exit_code, 0);
  EXPECT_NE(dump_nowhere.err.find("/nonexistent-map-dir"), std::string::npos) << dump_nowhere.err;
  const auto every_alone = testing::run_program(
      {fc, "--map-dump-every", "2", "--goal", "2,0", "--plan-route", "--eval", "1", "1", "1"}, 30s);
  EXPECT_EQ(every_alone.exit_code, 2);
  EXPECT_NE(every_alone.err.find("--map-dump-every needs --map-dump DIR"), std::string::npos)
      << every_alone.err;
  const auto slip_alone =
      testing::run_program({fc, "--odometry-arc-slip", "0.09", "--eval", "1", "1", "1"}, 30s);
  EXPECT_EQ(slip_alone.exit_code, 2);
  EXPECT_NE(slip_alone.err.find("--odometry-arc-slip needs --goal"), std::string::npos)
      << slip_alone.err;
  const auto door_alone =
      testing::run_program({fc, "--door-pass", "--goal", "2,0", "--eval", "1", "1", "1"}, 30s);
  EXPECT_EQ(door_alone.exit_code, 2);
  EXPECT_NE(door_alone.err.find("--door-pass needs --plan-route"), std::string::npos)
      << door_alone.err;
  const auto give_way_alone =
      testing::run_program({fc, "--give-way", "--eval", "1", "1", "1"}, 30s);
  EXPECT_EQ(give_way_alone.exit_code, 2);
  EXPECT_NE(give_way_alone.err.find("--give-way needs --goal"), std::string::npos)
      << give_way_alone.err;
}

}  // namespace
}  // namespace pmesh
