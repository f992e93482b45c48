#include "idl/service/heartbeat.h"

#include <unistd.h>

#include "idl/service/common_options.h"

namespace pmesh {

Heartbeat::Heartbeat(Participant& participant, std::string service,
                     std::chrono::milliseconds period)
    : writer_(participant), service_(std::move(service)), period_(period) {
  publish();
  thread_ = std::thread([this] { run(); });
}

Heartbeat::~Heartbeat() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
    state_ = pmesh_SERVICE_STOPPED;
  }
  wake_.notify_all();
  thread_.join();
  publish();
}

void Heartbeat::set_state(pmesh_ServiceState state, std::string message) {
  {
    std::lock_guard lock(mutex_);
    changed_ = state != state_ || message != message_;
    state_ = state;
    message_ = std::move(message);
  }
  wake_.notify_all();
}

void Heartbeat::run() {
  std::unique_lock lock(mutex_);
  while (!stopping_) {
    wake_.wait_for(lock, period_, [this] { return stopping_ || changed_; });
    if (stopping_) break;
    changed_ = false;
    lock.unlock();
    publish();
    lock.lock();
  }
}

void Heartbeat::publish() {
  pmesh_ServiceStatus status{};
  {
    std::lock_guard lock(mutex_);
    status.state = state_;
    set_text(status.message, message_);
  }
  set_text(status.service, service_);
  status.pid = static_cast<int32_t>(getpid());
  char host[64] = {};
  gethostname(host, sizeof host - 1);
  set_text(status.host, host);
  set_text(status.version, project_version());
  status.uptime_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
  try {
    writer_.write(status);
  } catch (const DdsError&) {
    // A heartbeat that cannot be sent is not worth stopping the service for.
  }
}

}  // namespace pmesh
