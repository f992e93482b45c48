// EventLoop: the one wait of a service, without DDS. It sleeps in poll(2) until the first of
//   - a Notifier was notified from another thread (a DDS reader's listener, for one),
//   - a file descriptor became readable (the robot link; the fd is asked for before each wait,
//     because it changes across reconnects),
//   - a timer fell due (periodic, or a deadline whose callback returns the next deadline),
//   - stop() was called or the stop fd (the shutdown signal's) became readable,
// then runs the callbacks of what is ready, in this thread, and waits again.
//
// Why poll on an eventfd and not a Cyclone waitset: a waitset cannot wait on a plain file
// descriptor (the serial or TCP link, the keyboard), while poll can wait on everything at once
// if the DDS side is reduced to a descriptor. So reader listeners (Cyclone's thread) and stop()
// only write the loop's eventfd, the timers become poll's timeout, and nothing sleeps for a fixed
// period: every wait ends on data, a deadline, the fd or shutdown. The DDS half is Executor.
#pragma once

#include <atomic>
#include <chrono>
#include <cstddef>
#include <deque>
#include <functional>
#include <vector>

#include "idl/posix/unique_fd.h"

namespace pmesh {

class EventLoop {
 public:
  using Clock = std::chrono::steady_clock;
  using TimePoint = Clock::time_point;
  using TimerId = std::size_t;
  // A deadline callback returns when it wants to run next; kNever disarms it.
  static constexpr TimePoint kNever = TimePoint::max();

  // Thread-safe handle that makes the loop run one callback in its own thread.
  class Notifier {
   public:
    // Callable from any thread (not from a signal handler); several calls before the loop
    // wakes run the callback once.
    void notify();

   private:
    friend class EventLoop;
    Notifier(EventLoop* loop, std::size_t slot) : loop_(loop), slot_(slot) {}
    EventLoop* loop_;
    std::size_t slot_;
  };

  EventLoop();  // throws std::system_error when the eventfd cannot be made
  ~EventLoop();
  EventLoop(const EventLoop&) = delete;
  EventLoop& operator=(const EventLoop&) = delete;

  // Registration happens before run() (not thread-safe against a running loop).
  Notifier add_notifier(std::function<void(TimePoint now)> on_notified);
  // `current_fd` is called before each wait; a negative fd is not waited on. `on_ready` runs
  // when the fd is readable or in error (so that the reader sees the error).
  void add_fd(std::function<int()> current_fd, std::function<void(TimePoint now)> on_ready);
  // Runs `fn` every `period`, first at now + period. A loop that fell behind (suspended, a slow
  // callback) runs it once and goes on from now, without a burst of catch-up calls.
  TimerId add_periodic(Clock::duration period, std::function<void(TimePoint now)> fn);
  // Runs `fn` at `first`, then at whatever it returns (kNever: not again until rescheduled).
  TimerId add_deadline(TimePoint first, std::function<TimePoint(TimePoint now)> fn);
  // Moves a timer's next run (for a deadline that another callback changed).
  void reschedule(TimerId id, TimePoint when);
  // The loop also stops when this fd becomes readable (the shutdown signal's fd).
  void add_stop_fd(int fd);

  // Runs until stop(). Returns at once when stop() was already called.
  void run();
  // Waits once (at most until `until`), runs what is ready, returns. False once stopped.
  bool spin_once(TimePoint until = kNever);
  // Makes run() return after the callback in progress; callable from any thread.
  void stop();
  bool stopped() const { return stopped_.load(); }

 private:
  struct Timer {
    TimePoint next;
    Clock::duration period{};  // zero: a deadline timer
    std::function<void(TimePoint)> periodic;
    std::function<TimePoint(TimePoint)> deadline;
  };
  struct Source {
    std::function<int()> current_fd;
    std::function<void(TimePoint)> on_ready;
    int bad_fd = -1;  // an fd poll called invalid: not waited on until current_fd changes
  };

  void wake();
  TimePoint next_timer() const;
  void run_due_timers(TimePoint now);

  posix::UniqueFd event_fd_;
  int stop_fd_ = -1;
  std::atomic<bool> stopped_{false};
  std::vector<std::function<void(TimePoint)>> notified_callbacks_;
  std::deque<std::atomic<bool>> pending_;  // per notifier; a deque keeps them in place
  std::vector<Source> fds_;
  std::vector<Timer> timers_;
};

}  // namespace pmesh
