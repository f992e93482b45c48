# services/sip_bridge: the ARCOS/SIP client between the robot (or simulator) and the mesh; the
# protocol itself is the peer library services/arcos (pmesh_arcos).

# The bridge's functional core: links, session, conversions, command gate. No DDS: it works on its
# own types (bridge_types.h) and links neither pmesh_types nor Cyclone.
add_library(pmesh_sip_bridge_core STATIC
  bridge_core.cc
  command_gate.cc
  command_ownership.cc
  odometry.cc
  serial_link.cc
  session.cc
  sonar_tracker.cc
  tcp_link.cc
  vel2.cc)
target_link_libraries(pmesh_sip_bridge_core PUBLIC pmesh_arcos pmesh_posix)
pmesh_export_headers(pmesh_sip_bridge_core HEADERS bridge_types.h byte_link.h robot_parameters.h CORE)

# The DDS adapter: the conversions to and from the topic types, and the service loop.
add_library(pmesh_sip_bridge STATIC idl_conversion.cc sip_bridge.cc)
target_link_libraries(pmesh_sip_bridge PUBLIC pmesh_sip_bridge_core pmesh_service)
pmesh_export_headers(pmesh_sip_bridge)

add_executable(sip-bridge main.cc)
target_link_libraries(sip-bridge PRIVATE pmesh_sip_bridge)
pmesh_export_headers(sip-bridge)
pmesh_install_programs(sip-bridge)
