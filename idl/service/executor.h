// Executor: a service's one loop, in the spirit of rclcpp's spin: DDS readers, each with a
// callback per sample, on top of an EventLoop (timers, the link fd, the shutdown signal). A
// reader's Cyclone listener only notifies the loop; the samples are taken and handed to the
// callback in the loop's thread, so a service's state is touched by one thread only.
//
//   Executor executor;
//   executor.add_reader(commands, [&](const pmesh_WheelCommand& c, const dds_sample_info_t&)
//   {...}); executor.loop().add_periodic(100ms, [&](auto now) {...}); executor.spin();   // returns
//   on SIGINT/SIGTERM (ShutdownSignal) or stop()
#pragma once

#include <cstddef>
#include <functional>
#include <vector>

#include "idl/runtime/reader.h"
#include "idl/service/event_loop.h"
#include "idl/service/shutdown_signal.h"

namespace pmesh {

class Executor {
 public:
  // The loop stops when shutdown is requested (ShutdownSignal), including before spin().
  Executor() { loop_.add_stop_fd(ShutdownSignal::fd()); }
  ~Executor() {
    // Listeners go before the loop they notify.
    for (auto& detach : detach_)
      detach();
  }
  Executor(const Executor&) = delete;
  Executor& operator=(const Executor&) = delete;

  // Calls fn(const T&, const dds_sample_info_t&) in the loop's thread for every sample the reader
  // takes (its robot filter and loss accounting apply), then after(n) once for the n samples of
  // that wake-up when n > 0 (for a service that acts on the latest of a batch only). The reader
  // must outlive the executor's spin; the executor removes its listener when destroyed.
  template <MeshSample T, typename Fn>
  void add_reader(Reader<T>& reader, Fn fn, std::function<void(std::size_t)> after = {}) {
    EventLoop::Notifier notifier = loop_.add_notifier(
        [&reader, fn = std::move(fn), after = std::move(after)](EventLoop::TimePoint) mutable {
          const std::size_t n = reader.take_each(fn);
          if (n > 0 && after) after(n);
        });
    reader.on_data([notifier](Reader<T>&) mutable { notifier.notify(); });
    // Samples that arrived before the listener was set are taken on the first round.
    notifier.notify();
    detach_.push_back([&reader] { reader.on_data(nullptr); });
  }

  EventLoop& loop() { return loop_; }

  // Runs until shutdown is requested or stop() is called.
  void spin() { loop_.run(); }
  bool spin_once(EventLoop::TimePoint until = EventLoop::kNever) { return loop_.spin_once(until); }
  void stop() { loop_.stop(); }

 private:
  EventLoop loop_;
  std::vector<std::function<void()>> detach_;
};

}  // namespace pmesh
