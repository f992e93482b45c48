#include "idl/service/shutdown_signal.h"

#include <pthread.h>
#include <signal.h>
#include <sys/eventfd.h>
#include <unistd.h>

#include <atomic>
#include <condition_variable>
#include <mutex>
#include <thread>

namespace pmesh {
namespace {

std::atomic<bool> g_requested{false};
std::atomic<int> g_signal{0};
std::mutex g_mutex;
std::condition_variable g_cv;

// Made on first use (by fd() or the first request), so a request before any loop asked for it
// still leaves it readable.
int shutdown_fd() {
  static const int fd = ::eventfd(0, EFD_NONBLOCK | EFD_CLOEXEC);
  return fd;
}

void notify() {
  {
    std::lock_guard lock(g_mutex);
    g_requested = true;
  }
  g_cv.notify_all();
  const uint64_t one = 1;
  [[maybe_unused]] const auto n = ::write(shutdown_fd(), &one, sizeof one);
}

}  // namespace

void ShutdownSignal::install() {
  static std::once_flag once;
  std::call_once(once, [] {
    sigset_t set;
    sigemptyset(&set);
    sigaddset(&set, SIGINT);
    sigaddset(&set, SIGTERM);
    pthread_sigmask(SIG_BLOCK, &set, nullptr);
    // A broken TCP peer must surface as an error from send(), not kill the process.
    signal(SIGPIPE, SIG_IGN);
    std::thread([set] {
      for (;;) {
        int sig = 0;
        if (sigwait(&set, &sig) == 0) {
          g_signal = sig;
          notify();
        }
      }
    }).detach();
  });
}

bool ShutdownSignal::requested() {
  return g_requested.load();
}

void ShutdownSignal::request() {
  notify();
}

bool ShutdownSignal::wait_for(std::chrono::nanoseconds duration) {
  std::unique_lock lock(g_mutex);
  return !g_cv.wait_for(lock, duration, [] { return g_requested.load(); });
}

int ShutdownSignal::fd() {
  return shutdown_fd();
}

int ShutdownSignal::signal_number() {
  return g_signal.load();
}

}  // namespace pmesh
