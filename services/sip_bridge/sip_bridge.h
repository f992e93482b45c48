// SipBridge: the DDS shell around BridgeCore. It subscribes to this robot's WheelCommand,
// publishes SonarScan and RobotState, and runs the service loop (Executor): it wakes on bytes from
// the robot, a WheelCommand arriving, the core's next deadline or shutdown, and never polls.
#pragma once

#include <functional>
#include <memory>
#include <string>

#include "idl/runtime/participant.h"
#include "services/sip_bridge/bridge_core.h"
#include "services/sip_bridge/byte_link.h"

namespace pmesh::sip_bridge {

// The link flags of sip-bridge, and the link they describe.
struct LinkOptions {
  std::string tcp = "127.0.0.1:8101";
  std::string serial;  // non-empty: use this serial device instead of TCP
  int baud = 9600;
};
// Throws std::invalid_argument naming the bad flag.
std::unique_ptr<ByteLink> make_link(const LinkOptions& options);

class SipBridge {
 public:
  // `on_link` hears link status changes (the service heartbeat reports them).
  SipBridge(Participant& participant, BridgeConfig config, std::unique_ptr<ByteLink> link,
            std::function<void(LinkStatus, const std::string&)> on_link = {});
  ~SipBridge();
  SipBridge(const SipBridge&) = delete;
  SipBridge& operator=(const SipBridge&) = delete;

  // Runs until shutdown is requested (ShutdownSignal) or stop() is called; stops the robot and
  // closes the session before returning 0.
  int run();

  // Makes run() return (at once if it has not started); callable from any thread.
  void stop();

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace pmesh::sip_bridge
