// ServiceContext and run_service: the skeleton every mesh service runs in.
//
// A service's main() parses its flags (common ones from add_common_options, its own besides),
// then hands a body to run_service, which sets up logging and signal handling, joins the DDS
// domain, starts the 1 Hz heartbeat, runs the body and reports its end:
//
//   int main(int argc, char** argv) {
//     pmesh::CommonOptions common;
//     BridgeConfig config;
//     CLI::App app{"sip-bridge: ARCOS client between the robot and the mesh"};
//     pmesh::add_common_options(app, common, "sip-bridge");
//     ...own flags into config...
//     CLI11_PARSE(app, argc, argv);
//     return pmesh::run_service("sip-bridge", common, [&](pmesh::ServiceContext& ctx) {
//       SipBridge bridge(ctx, config);
//       return bridge.run();   // returns when ctx.stop_requested(); stops the robot first
//     });
//   }
#pragma once

#include <functional>
#include <string>

#include "idl/runtime/participant.h"
#include "idl/service/common_options.h"
#include "idl/service/heartbeat.h"
#include "idl/service/shutdown_signal.h"

namespace pmesh {

class ServiceContext {
 public:
  ServiceContext(std::string service, const CommonOptions& options);

  Participant& participant() { return participant_; }
  const std::string& service() const { return service_; }
  const std::string& robot() const { return participant_.robot(); }

  // Shutdown was asked for (SIGINT, SIGTERM or request_stop()).
  bool stop_requested() const { return ShutdownSignal::requested(); }
  void request_stop() { ShutdownSignal::request(); }
  // Sleeps `duration` or until shutdown; false when shutdown was asked for.
  bool wait_for(std::chrono::nanoseconds duration) { return ShutdownSignal::wait_for(duration); }

  // What the heartbeat reports.
  void set_state(pmesh_ServiceState state, std::string message = {}) {
    heartbeat_.set_state(state, std::move(message));
  }

 private:
  std::string service_;
  Participant participant_;
  Heartbeat heartbeat_;
};

// Runs `body` inside a ServiceContext and returns the process exit code: the body's, or 1 when
// set-up or the body threw (the error is logged, naming what failed).
int run_service(const std::string& service, const CommonOptions& options,
                const std::function<int(ServiceContext&)>& body);

}  // namespace pmesh
