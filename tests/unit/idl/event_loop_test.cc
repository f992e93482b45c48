// EventLoop without DDS: timers, deadlines, a changing fd, notifiers from other threads, stop and
// the shutdown signal. Judged by events and their order, never by how long a wait took.
#include "idl/service/event_loop.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <thread>
#include <vector>

#include "idl/service/shutdown_signal.h"

namespace pmesh {
namespace {

using namespace std::chrono_literals;
using TimePoint = EventLoop::TimePoint;

struct Pipe {
  Pipe() { EXPECT_EQ(::pipe(fds), 0); }
  ~Pipe() {
    ::close(fds[0]);
    ::close(fds[1]);
  }
  int fds[2] = {-1, -1};
};

TEST(EventLoop, PeriodicTimerRunsNoEarlierThanItsPeriodAndRepeats) {
  EventLoop loop;
  const TimePoint start = EventLoop::Clock::now();
  std::vector<TimePoint> runs;
  loop.add_periodic(2ms, [&](TimePoint now) {
    runs.push_back(now);
    if (runs.size() == 3) loop.stop();
  });
  loop.run();
  ASSERT_EQ(runs.size(), 3u);
  EXPECT_GE(runs[0], start + 2ms);
  EXPECT_GE(runs[1], runs[0]);
  EXPECT_GE(runs[2], start + 6ms);
}

TEST(EventLoop, DeadlineCallbackChoosesItsNextRunAndKNeverDisarmsIt) {
  EventLoop loop;
  const TimePoint start = EventLoop::Clock::now();
  std::vector<TimePoint> runs;
  int periodic = 0;
  loop.add_deadline(start + 1ms, [&](TimePoint now) {
    runs.push_back(now);
    return runs.size() < 2 ? now + 3ms : EventLoop::kNever;
  });
  // A later periodic timer ends the test; the deadline must not have run again by then.
  loop.add_periodic(10ms, [&](TimePoint) {
    if (++periodic == 2) loop.stop();
  });
  loop.run();
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_GE(runs[0], start + 1ms);
  EXPECT_GE(runs[1], runs[0] + 3ms);
}

TEST(EventLoop, RescheduledDeadlineRunsAtTheNewTime) {
  EventLoop loop;
  const TimePoint start = EventLoop::Clock::now();
  TimePoint ran{};
  const auto id = loop.add_deadline(EventLoop::kNever, [&](TimePoint now) {
    ran = now;
    loop.stop();
    return EventLoop::kNever;
  });
  loop.reschedule(id, start + 2ms);
  loop.run();
  EXPECT_GE(ran, start + 2ms);
}

TEST(EventLoop, FdReadableRunsItsCallbackAndTheFdIsAskedForEachWait) {
  EventLoop loop;
  Pipe a, b;
  int current = a.fds[0];
  std::vector<char> got;
  loop.add_fd([&] { return current; },
              [&](TimePoint) {
                char c = 0;
                ASSERT_EQ(::read(current, &c, 1), 1);
                got.push_back(c);
                // The link reconnected: from now on the other descriptor.
                current = b.fds[0];
                if (got.size() == 2) loop.stop();
              });
  ASSERT_EQ(::write(a.fds[1], "x", 1), 1);
  ASSERT_EQ(::write(b.fds[1], "y", 1), 1);
  loop.run();
  EXPECT_EQ(got, (std::vector<char>{'x', 'y'}));
}

TEST(EventLoop, NegativeFdIsNotWaitedOn) {
  EventLoop loop;
  bool ran = false;
  loop.add_fd([] { return -1; }, [&](TimePoint) { ran = true; });
  loop.add_deadline(EventLoop::Clock::now() + 1ms, [&](TimePoint) {
    loop.stop();
    return EventLoop::kNever;
  });
  loop.run();
  EXPECT_FALSE(ran);
}

TEST(EventLoop, NotifierFromAnotherThreadRunsTheCallbackInTheLoopThread) {
  EventLoop loop;
  const auto loop_thread = std::this_thread::get_id();
  std::thread::id ran_in;
  int runs = 0;
  EventLoop::Notifier notifier = loop.add_notifier([&](TimePoint) {
    ran_in = std::this_thread::get_id();
    ++runs;
    loop.stop();
  });
  std::thread other([&] { notifier.notify(); });
  loop.run();
  other.join();
  EXPECT_EQ(runs, 1);
  EXPECT_EQ(ran_in, loop_thread);
}

TEST(EventLoop, SeveralNotifiesBeforeTheWakeRunTheCallbackOnce) {
  EventLoop loop;
  int runs = 0;
  EventLoop::Notifier notifier = loop.add_notifier([&](TimePoint) { ++runs; });
  notifier.notify();
  notifier.notify();
  notifier.notify();
  EXPECT_TRUE(loop.spin_once());
  EXPECT_EQ(runs, 1);
}

TEST(EventLoop, SpinOnceReturnsAtItsLimitWithNothingReady) {
  EventLoop loop;
  const TimePoint until = EventLoop::Clock::now() + 1ms;
  EXPECT_TRUE(loop.spin_once(until));
  EXPECT_GE(EventLoop::Clock::now(), until);
}

TEST(EventLoop, StopFromAnotherThreadEndsAWaitWithoutTimers) {
  EventLoop loop;
  std::thread other([&] { loop.stop(); });
  loop.run();  // no timer, no fd: only stop() can end this
  other.join();
  EXPECT_TRUE(loop.stopped());
  EXPECT_FALSE(loop.spin_once());
}

TEST(EventLoop, StopInsideACallbackSkipsTheRest) {
  EventLoop loop;
  int second = 0;
  EventLoop::Notifier first = loop.add_notifier([&](TimePoint) { loop.stop(); });
  EventLoop::Notifier other = loop.add_notifier([&](TimePoint) { ++second; });
  first.notify();
  other.notify();
  loop.run();
  EXPECT_EQ(second, 0);
}

// Last in this file: the shutdown request is for the whole process and cannot be taken back.
TEST(EventLoop, ShutdownSignalEndsTheLoopAndStaysSet) {
  EventLoop loop;
  loop.add_stop_fd(ShutdownSignal::fd());
  std::thread other([] { ShutdownSignal::request(); });
  loop.run();
  other.join();
  EXPECT_TRUE(ShutdownSignal::requested());
  // A loop made after the request does not wait at all.
  EventLoop late;
  late.add_stop_fd(ShutdownSignal::fd());
  EXPECT_FALSE(late.spin_once());
}

}  // namespace
}  // namespace pmesh
