#include "idl/service/service_context.h"

#include <spdlog/spdlog.h>

#include <exception>

#include "idl/service/logging.h"

namespace pmesh {

ServiceContext::ServiceContext(std::string service, const CommonOptions& options)
    : service_(std::move(service)),
      participant_(options.participant_config()),
      heartbeat_(participant_, service_) {}

int run_service(const std::string& service, const CommonOptions& options,
                const std::function<int(ServiceContext&)>& body) {
  ShutdownSignal::install();
  try {
    setup_logging(service, options.log_level);
  } catch (const std::exception& e) {
    fprintf(stderr, "%s: %s\n", service.c_str(), e.what());
    return 2;
  }
  try {
    ServiceContext context(service, options);
    spdlog::info("{} {} for robot '{}' on DDS domain {}", service, project_version(), options.robot,
                 options.domain);
    context.set_state(pmesh_SERVICE_RUNNING);
    const int code = body(context);
    context.set_state(pmesh_SERVICE_STOPPING);
    if (const int sig = ShutdownSignal::signal_number()) spdlog::info("stopped by signal {}", sig);
    return code;
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 1;
  }
}

}  // namespace pmesh
