// sip-bridge: the ARCOS client between the robot (or pioneer-sim) and the mesh.
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>

#include "idl/service/service_context.h"
#include "idl/validation/cli_checks.h"
#include "services/sip_bridge/sip_bridge.h"

namespace {
constexpr auto kCommandTimeout = pmesh::validation::Range::closed(0.05, 60, "s");
}  // namespace

int main(int argc, char** argv) {
  pmesh::CommonOptions common;
  pmesh::sip_bridge::LinkOptions link;
  double command_timeout_s = 0.5;
  CLI::App app{
      "sip-bridge: ARCOS/SIP client between the robot's microcontroller (or pioneer-sim) and the "
      "mesh"};
  pmesh::add_common_options(app, common, "sip-bridge");
  app.add_option("--tcp", link.tcp, "robot (simulator) address host:port")->capture_default_str();
  app.add_option("--serial", link.serial,
                 "serial device of a real robot, e.g. /dev/ttyS0 (instead of --tcp)");
  app.add_option("--baud", link.baud,
                 "serial rate to try first (9600..115200); the usual rates follow")
      ->capture_default_str()
      ->check(CLI::IsMember({9600, 19200, 38400, 57600, 115200}));
  app.add_option("--command-timeout", command_timeout_s,
                 "seconds without a fresh WheelCommand before the robot is stopped")
      ->capture_default_str()
      ->check(pmesh::validation::checked(kCommandTimeout));
  CLI11_PARSE(app, argc, argv);
  try {
    (void)pmesh::sip_bridge::make_link(link);  // flag errors before joining the mesh
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sip-bridge: %s\n", e.what());
    return 2;
  }

  return pmesh::run_service("sip-bridge", common, [&](pmesh::ServiceContext& ctx) {
    pmesh::sip_bridge::BridgeConfig config;
    config.commands.timeout =
        pmesh::validation::checked_seconds("--command-timeout", command_timeout_s, kCommandTimeout);
    pmesh::sip_bridge::SipBridge bridge(
        ctx.participant(), config, pmesh::sip_bridge::make_link(link),
        [&ctx](pmesh::sip_bridge::LinkStatus status, const std::string& what) {
          if (status == pmesh::sip_bridge::LinkStatus::Connected) {
            ctx.set_state(pmesh_SERVICE_RUNNING, "connected to " + what);
          } else {
            ctx.set_state(pmesh_SERVICE_DEGRADED, "no robot link (" + what + ")");
          }
        });
    return bridge.run();
  });
}
