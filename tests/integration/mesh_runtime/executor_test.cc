// Executor over real DDS: a reader's samples reach its callback in the spinning thread, including
// samples that were waiting before the reader was registered and samples written from inside a
// callback (Cyclone delivers those synchronously, on the same thread).
#include "idl/service/executor.h"

#include <gtest/gtest.h>

#include <chrono>
#include <thread>
#include <vector>

#include "idl/runtime/writer.h"
#include "tests/support/test_environment.h"

namespace pmesh {
namespace {

using namespace std::chrono_literals;

TEST(Executor, DispatchesEverySampleInTheSpinningThread) {
  Participant participant(testing::test_participant_config("executor"));
  Writer<pmesh_WheelCommand> writer(participant);
  Reader<pmesh_WheelCommand> reader(participant, {.qos = std::nullopt, .robot = "executor"});
  ASSERT_TRUE(writer.wait_for_readers(1, 10s));

  auto send = [&](float left) {
    pmesh_WheelCommand c{};
    c.left_mps = left;
    writer.write(c);
  };
  send(1);  // before the reader is on the executor: taken on the first round

  Executor executor;
  std::vector<float> seen;
  std::vector<std::thread::id> threads;
  executor.add_reader(reader, [&](const pmesh_WheelCommand& c, const dds_sample_info_t&) {
    seen.push_back(c.left_mps);
    threads.push_back(std::this_thread::get_id());
    if (seen.size() == 5) {
      executor.stop();
    } else {
      send(c.left_mps + 1);  // the next one, from inside the callback
    }
  });
  // A safety net so that a broken dispatch fails instead of hanging; it never fires when the
  // samples arrive.
  bool timed_out = false;
  executor.loop().add_deadline(EventLoop::Clock::now() + 20s, [&](EventLoop::TimePoint) {
    timed_out = true;
    executor.stop();
    return EventLoop::kNever;
  });
  executor.spin();

  EXPECT_FALSE(timed_out);
  EXPECT_EQ(seen, (std::vector<float>{1, 2, 3, 4, 5}));
  for (const auto& id : threads)
    EXPECT_EQ(id, std::this_thread::get_id());
}

TEST(Executor, SamplesFromAnotherThreadWakeTheLoop) {
  Participant participant(testing::test_participant_config("executor-x"));
  Writer<pmesh_WheelCommand> writer(participant);
  Reader<pmesh_WheelCommand> reader(participant, {.qos = std::nullopt, .robot = "executor-x"});
  ASSERT_TRUE(writer.wait_for_readers(1, 10s));
  Executor executor;
  int seen = 0;
  executor.add_reader(reader, [&](const pmesh_WheelCommand&, const dds_sample_info_t&) {
    ++seen;
    executor.stop();
  });
  std::thread other([&] {
    pmesh_WheelCommand c{};
    writer.write(c);
  });
  executor.spin();  // no timer at all: only the sample can end this wait
  other.join();
  EXPECT_EQ(seen, 1);
}

}  // namespace
}  // namespace pmesh
