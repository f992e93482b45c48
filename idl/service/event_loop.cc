#include "idl/service/event_loop.h"

#include <poll.h>
#include <sys/eventfd.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <ctime>
#include <system_error>

namespace pmesh {

void EventLoop::Notifier::notify() {
  loop_->pending_[slot_].store(true);
  loop_->wake();
}

EventLoop::EventLoop() : event_fd_(::eventfd(0, EFD_NONBLOCK | EFD_CLOEXEC)) {
  if (!event_fd_.valid()) {
    throw std::system_error(errno, std::generic_category(), "EventLoop: eventfd");
  }
}

EventLoop::~EventLoop() = default;

void EventLoop::wake() {
  const uint64_t one = 1;
  // A full counter (never in practice) still leaves the fd readable: the wake is not lost.
  [[maybe_unused]] const auto n = ::write(event_fd_.get(), &one, sizeof one);
}

EventLoop::Notifier EventLoop::add_notifier(std::function<void(TimePoint)> on_notified) {
  notified_callbacks_.push_back(std::move(on_notified));
  pending_.emplace_back(false);
  return Notifier(this, notified_callbacks_.size() - 1);
}

void EventLoop::add_fd(std::function<int()> current_fd, std::function<void(TimePoint)> on_ready) {
  fds_.push_back(Source{std::move(current_fd), std::move(on_ready)});
}

EventLoop::TimerId EventLoop::add_periodic(Clock::duration period,
                                           std::function<void(TimePoint)> fn) {
  timers_.push_back(Timer{Clock::now() + period, period, std::move(fn), {}});
  return timers_.size() - 1;
}

EventLoop::TimerId EventLoop::add_deadline(TimePoint first,
                                           std::function<TimePoint(TimePoint)> fn) {
  timers_.push_back(Timer{first, {}, {}, std::move(fn)});
  return timers_.size() - 1;
}

void EventLoop::reschedule(TimerId id, TimePoint when) {
  timers_.at(id).next = when;
}

void EventLoop::add_stop_fd(int fd) {
  stop_fd_ = fd;
}

void EventLoop::stop() {
  stopped_.store(true);
  wake();
}

EventLoop::TimePoint EventLoop::next_timer() const {
  TimePoint next = kNever;
  for (const Timer& t : timers_)
    next = std::min(next, t.next);
  return next;
}

void EventLoop::run_due_timers(TimePoint now) {
  for (Timer& t : timers_) {
    if (stopped()) return;
    if (t.next > now) continue;
    if (t.period.count() > 0) {
      t.next += t.period;
      if (t.next <= now) t.next = now + t.period;  // fell behind: no burst of catch-up calls
      t.periodic(now);
    } else {
      t.next = kNever;  // the callback says when it wants to run again
      t.next = t.deadline(now);
    }
  }
}

void EventLoop::run() {
  while (spin_once()) {
  }
}

bool EventLoop::spin_once(TimePoint until) {
  if (stopped()) return false;

  // What to wait on: the wake eventfd, the stop fd, the sources' current fds.
  std::vector<pollfd> polled;
  polled.reserve(2 + fds_.size());
  polled.push_back({event_fd_.get(), POLLIN, 0});
  polled.push_back({stop_fd_, POLLIN, 0});  // a negative fd is ignored by poll
  std::vector<int> source_fd(fds_.size(), -1);
  for (std::size_t i = 0; i < fds_.size(); ++i) {
    const int fd = fds_[i].current_fd();
    if (fd != fds_[i].bad_fd) fds_[i].bad_fd = -1;
    source_fd[i] = fd >= 0 && fd != fds_[i].bad_fd ? fd : -1;
    polled.push_back({source_fd[i], POLLIN, 0});
  }

  // The timeout is the nearest timer (or `until`), in nanoseconds: ppoll, not poll's
  // milliseconds, so a deadline is neither missed by rounding down nor overshot by a millisecond.
  const TimePoint wake_at = std::min(next_timer(), until);
  timespec timeout{};
  timespec* timeout_ptr = nullptr;
  if (wake_at != kNever) {
    const auto left = std::max<Clock::duration>(wake_at - Clock::now(), Clock::duration::zero());
    const auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(left).count();
    timeout.tv_sec = static_cast<time_t>(ns / 1000000000);
    timeout.tv_nsec = static_cast<long>(ns % 1000000000);
    timeout_ptr = &timeout;
  }
  const int n = ::ppoll(polled.data(), polled.size(), timeout_ptr, nullptr);
  if (n < 0 && errno != EINTR)
    throw std::system_error(errno, std::generic_category(), "EventLoop: ppoll");

  if (n > 0 && (polled[0].revents & POLLIN)) {
    uint64_t count = 0;
    [[maybe_unused]] const auto r = ::read(event_fd_.get(), &count, sizeof count);
  }
  if (n > 0 && polled[1].revents != 0) stopped_.store(true);
  if (stopped()) return false;

  const TimePoint now = Clock::now();
  // Notified sources first (new samples), then the fds, then the timers: a timer that a sample
  // or a byte reschedules sees the new state.
  for (std::size_t i = 0; i < pending_.size() && !stopped(); ++i) {
    // Cleared before the callback runs: a notify() during the callback runs it again.
    if (pending_[i].exchange(false)) notified_callbacks_[i](now);
  }
  for (std::size_t i = 0; n > 0 && i < fds_.size() && !stopped(); ++i) {
    const short revents = polled[2 + i].revents;
    if (revents == 0) continue;
    if (revents & POLLNVAL) {
      fds_[i].bad_fd = source_fd[i];  // closed under us: do not spin on it
      continue;
    }
    fds_[i].on_ready(now);
  }
  run_due_timers(Clock::now());
  return !stopped();
}

}  // namespace pmesh
