// WheelCommand arbitration by DDS exclusive ownership, judged by which writer's samples a reader
// of the topic's profile (the bridge's) receives:
//   - two writers at the same strength (a second controller): only one is obeyed, not both;
//   - an operator above the controller's strength takes over, and when its writer goes away or
//     misses its deadline the controller drives again;
//   - pmesh-topic pub writes below the controller unless told --take-over.
#include <gtest/gtest.h>

#include <functional>
#include <set>
#include <thread>

#include "idl/runtime/participant.h"
#include "idl/runtime/reader.h"
#include "idl/runtime/writer.h"
#include "tests/support/child_process.h"
#include "tests/support/test_environment.h"

namespace pmesh {
namespace {

using namespace std::chrono_literals;

QosSettings command_qos(int strength) {
  QosSettings q = default_qos(QosKind::Command, TopicTraits<pmesh_WheelCommand>::nominal_period);
  q.ownership_strength = strength;
  return q;
}

class CommandOwnership : public ::testing::Test {
 protected:
  CommandOwnership()
      : participant_(testing::test_participant_config("own-robot")),
        reader_(participant_, ReaderOptions{.qos = std::nullopt, .robot = "own-robot"}) {}

  static void send(Writer<pmesh_WheelCommand>& w, float speed, const char* source) {
    pmesh_WheelCommand c{};
    c.left_mps = speed;
    c.right_mps = speed;
    set_text(c.source, source);
    w.write(c);
  }

  // Sends one command from each writer in turn, `rounds` times, and returns the sources the
  // reader received in that time (what the bridge would obey).
  std::multiset<std::string> exchange(
      const std::vector<std::pair<Writer<pmesh_WheelCommand>*, const char*>>& writers, int rounds) {
    std::multiset<std::string> got;
    for (int i = 0; i < rounds; ++i) {
      for (const auto& [w, source] : writers)
        send(*w, 0.1f, source);
      std::this_thread::sleep_for(20ms);  // pacing only; the verdict is what arrives
      reader_.take_each(
          [&](const pmesh_WheelCommand& c, const dds_sample_info_t&) { got.insert(c.source); });
    }
    return got;
  }

  bool until_receives(const char* source, const std::function<void()>& step) {
    const auto deadline = std::chrono::steady_clock::now() + 20s;  // a guard against hanging
    while (std::chrono::steady_clock::now() < deadline) {
      step();
      bool seen = false;
      reader_.take_each(
          [&](const pmesh_WheelCommand& c, const dds_sample_info_t&) {
            seen = seen || std::string(c.source) == source;
          },
          20ms);
      if (seen) return true;
    }
    return false;
  }

  Participant participant_;
  Reader<pmesh_WheelCommand> reader_;
};

TEST_F(CommandOwnership, TheProfileIsExclusive) {
  EXPECT_TRUE(reader_.qos().exclusive_ownership);
}

TEST_F(CommandOwnership, ASecondControllerIsNotObeyedAsWell) {
  Writer<pmesh_WheelCommand> a(participant_, command_qos(kControllerStrength));
  Writer<pmesh_WheelCommand> b(participant_, command_qos(kControllerStrength));
  ASSERT_TRUE(a.wait_for_readers(1, 10s) && b.wait_for_readers(1, 10s));
  // Until both are matched on the reader's side too, the first one may drive alone.
  const auto deadline = std::chrono::steady_clock::now() + 20s;  // a guard against hanging
  while (reader_.status().matched_writers < 2 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(10ms);
  ASSERT_EQ(reader_.status().matched_writers, 2u);
  (void)exchange({{&a, "a"}, {&b, "b"}}, 10);
  const auto got = exchange({{&a, "a"}, {&b, "b"}}, 20);
  // One of them drives (DDS's tie-break), never both interleaved.
  EXPECT_TRUE(got.count("a") == 0 || got.count("b") == 0)
      << got.count("a") << " " << got.count("b");
  EXPECT_GT(got.size(), 0u);
}

TEST_F(CommandOwnership, AStrongerOperatorTakesOverAndHandsBackWhenItGoesAway) {
  Writer<pmesh_WheelCommand> controller(participant_, command_qos(kControllerStrength));
  ASSERT_TRUE(controller.wait_for_readers(1, 10s));
  ASSERT_TRUE(until_receives("controller", [&] { send(controller, 0.3f, "controller"); }));
  {
    Writer<pmesh_WheelCommand> op(participant_, command_qos(kTakeOverStrength));
    ASSERT_TRUE(op.wait_for_readers(1, 10s));
    ASSERT_TRUE(until_receives("operator", [&] {
      send(controller, 0.3f, "controller");
      send(op, 0.0f, "operator");
    }));
    const auto got = exchange({{&controller, "controller"}, {&op, "operator"}}, 10);
    EXPECT_EQ(got.count("controller"), 0u) << "the controller still drives";
    EXPECT_GT(got.count("operator"), 0u);
  }  // the operator's writer goes away
  EXPECT_TRUE(until_receives("controller", [&] { send(controller, 0.3f, "controller"); }));
}

TEST_F(CommandOwnership, AnOperatorThatFallsSilentHandsBackAfterItsDeadline) {
  Writer<pmesh_WheelCommand> controller(participant_, command_qos(kControllerStrength));
  Writer<pmesh_WheelCommand> op(participant_, command_qos(kTakeOverStrength));
  ASSERT_TRUE(controller.wait_for_readers(1, 10s) && op.wait_for_readers(1, 10s));
  ASSERT_TRUE(until_receives("operator", [&] {
    send(controller, 0.3f, "controller");
    send(op, 0.0f, "operator");
  }));
  // The operator stops writing but its writer stays: past the deadline (2.5 periods) the
  // ownership passes back.
  EXPECT_TRUE(until_receives("controller", [&] { send(controller, 0.3f, "controller"); }));
}

TEST_F(CommandOwnership, PmeshTopicPubDrivesOnlyWhenToldToTakeOver) {
  Writer<pmesh_WheelCommand> controller(participant_, command_qos(kControllerStrength));
  ASSERT_TRUE(controller.wait_for_readers(1, 10s));
  ASSERT_TRUE(until_receives("controller", [&] { send(controller, 0.3f, "controller"); }));
  auto pub = [](bool take_over) {
    std::vector<std::string> argv{testing::program("pmesh-topic"),
                                  "pub",
                                  "WheelCommand",
                                  R"({"left_mps": -0.5, "right_mps": 0.5, "source": "operator"})",
                                  "--rate",
                                  "20",
                                  "--count",
                                  "40",
                                  "--robot",
                                  "own-robot",
                                  "--domain",
                                  std::to_string(testing::test_domain())};
    if (take_over) argv.push_back("--take-over");
    return std::make_unique<testing::ChildProcess>(argv);
  };
  {
    auto below = pub(false);
    std::multiset<std::string> got;
    while (below->running()) {
      const auto more = exchange({{&controller, "controller"}}, 5);
      got.insert(more.begin(), more.end());
    }
    EXPECT_EQ(below->wait(10s), 0) << below->stderr_text();
    EXPECT_NE(below->stderr_text().find("strength 50"), std::string::npos) << below->stderr_text();
    EXPECT_EQ(got.count("operator"), 0u) << "a writer below the controller was obeyed";
    EXPECT_GT(got.count("controller"), 0u);
  }
  {
    auto above = pub(true);
    EXPECT_TRUE(until_receives("operator", [&] { send(controller, 0.3f, "controller"); }))
        << above->stderr_text();
    EXPECT_EQ(above->wait(20s), 0) << above->stderr_text();
    EXPECT_NE(above->stderr_text().find("strength 200"), std::string::npos);
  }
  EXPECT_TRUE(until_receives("controller", [&] { send(controller, 0.3f, "controller"); }));
}

}  // namespace
}  // namespace pmesh
