// Heartbeat: publishes the service's ServiceStatus once a second (name, robot, pid, host, state,
// uptime, a message), transient-local so a dashboard that starts later sees it at once. On
// destruction it publishes a last STOPPED status.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <string>
#include <thread>

#include "ServiceStatus.h"
#include "idl/runtime/writer.h"

namespace pmesh {

class Heartbeat {
 public:
  Heartbeat(Participant& participant, std::string service,
            std::chrono::milliseconds period = std::chrono::seconds(1));
  ~Heartbeat();
  Heartbeat(const Heartbeat&) = delete;
  Heartbeat& operator=(const Heartbeat&) = delete;

  // Changes what the next beats say; a change of state is published at once.
  void set_state(pmesh_ServiceState state, std::string message = {});

 private:
  void run();
  void publish();

  Writer<pmesh_ServiceStatus> writer_;
  std::string service_;
  std::chrono::milliseconds period_;
  std::chrono::steady_clock::time_point started_ = std::chrono::steady_clock::now();
  std::mutex mutex_;
  std::condition_variable wake_;
  pmesh_ServiceState state_ = pmesh_SERVICE_STARTING;
  std::string message_;
  bool stopping_ = false;
  bool changed_ = false;
  std::thread thread_;
};

}  // namespace pmesh
