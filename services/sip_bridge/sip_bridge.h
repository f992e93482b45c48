// SipBridge: the DDS shell around BridgeCore. It subscribes to this robot's WheelCommand,
// publishes SonarScan and RobotState, and runs one event loop that wakes on bytes from the robot
// or a WheelCommand arriving (no polling delay on either path).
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
  // `stop_requested` is polled by run(); `on_link` hears link status changes (the service
  // heartbeat reports them).
  SipBridge(Participant& participant, BridgeConfig config, std::unique_ptr<ByteLink> link,
            std::function<bool()> stop_requested,
            std::function<void(LinkStatus, const std::string&)> on_link = {});
  ~SipBridge();
  SipBridge(const SipBridge&) = delete;
  SipBridge& operator=(const SipBridge&) = delete;

  // Runs until stop_requested(); stops the robot and closes the session before returning 0.
  int run();

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace pmesh::sip_bridge
