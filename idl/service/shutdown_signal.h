// ShutdownSignal: turns SIGINT and SIGTERM into a flag, a wait that returns early and a file
// descriptor that service loops wait on, without doing anything unsafe inside a signal handler.
//
// install() blocks the two signals in the calling thread (so in every thread created after it,
// Cyclone's included) and starts one thread that receives them with sigwait().
#pragma once

#include <chrono>

namespace pmesh {

class ShutdownSignal {
 public:
  // Call once, at the top of main, before any other thread starts.
  static void install();

  // True once SIGINT or SIGTERM arrived, or request() was called.
  static bool requested();

  // Asks for shutdown from inside the program (a fatal error, the end of --duration).
  static void request();

  // Sleeps for `duration` or until shutdown is requested; false when shutdown was requested.
  static bool wait_for(std::chrono::nanoseconds duration);

  // The signal that asked for shutdown, 0 when none did.
  static int signal_number();

  // A file descriptor that becomes readable when shutdown is requested and stays readable (it
  // is never drained): event loops poll it to end their wait (EventLoop::add_stop_fd).
  static int fd();
};

}  // namespace pmesh
